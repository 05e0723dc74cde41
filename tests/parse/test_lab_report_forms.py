"""A student's lab report and a lab's run sheet: two past-tense steps joined by "and", "3x
again", "another hour", a dye loading's wait said with the loading verb, tapping to mix."""

from __future__ import annotations

import pytest

from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol

_START = "Peptide ELISA\n\nAdd 100 µL of coating solution to each well.\n"


def _ops(text: str) -> list[tuple]:
    out = []
    for step in parse_protocol(_START + text).instrument[1:]:
        if step.op == "wash":
            out.append(("wash", step.repeats))
        elif step.op == "incubate":
            out.append(("incubate", resolve(step.duration_s)))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("sentence, expected", [
    ("The next morning we flicked out the coating and washed the plate 3 times with PBS-T.",
     [("wash", 3)]),
    ("I aspirated the medium, added 100 µL of PBS and incubated for 10 min.",
     [("remove",), ("dispense",), ("incubate", 600.0)]),
    ("We removed the buffer and then added 50 µl of substrate.", [("remove",), ("dispense",)]),
])
def test_a_second_past_tense_step_of_the_same_subject_is_a_step(sentence, expected):
    assert _ops(sentence) == expected


def test_a_participle_inside_a_liquid_name_is_no_step():
    assert _ops("We added 50 µL of the diluted and filtered sample.") == [("dispense",)]


@pytest.mark.parametrize("sentence, repeats", [
    ("After blocking we washed 3x again the same way.", 3),
    ("Wash 2x more with PBS-T.", 2),
    ("We rinsed 4x over with water.", 4),
])
def test_a_count_with_again_or_more_after_it_is_the_count(sentence, repeats):
    assert _ops(sentence) == [("wash", repeats)]


@pytest.mark.parametrize("sentence, seconds", [
    ("Incubate for another hour at 37 °C.", 3600.0),
    ("Another hour at 37 °C.", 3600.0),
    ("Leave another 10 min.", 600.0),
])
def test_another_hour_is_one_hour(sentence, seconds):
    assert _ops(sentence) == [("incubate", seconds)]


def test_another_before_a_volume_is_no_part_of_the_liquid():
    steps = parse_protocol(_START + "Add another 50 µL of buffer.\n").instrument
    assert (steps[1].reagent, steps[1].volume_ul) == ("buffer", 50.0)


@pytest.mark.parametrize("sentence", [
    "Load 30 min, 37C, 5% CO2, foil on top.",
    "Load for 30 min at 37 °C.",
    "Load 30 min at 37 °C in the incubator.",
])
def test_a_loading_verb_with_only_a_time_is_the_wait(sentence):
    assert _ops(sentence) == [("incubate", 1800.0)]


@pytest.mark.parametrize("sentence", [
    "Tap the plate on the sides a few times to mix.",
    "Tap the plate against the bench to mix.",
    "Gently tap the side of the plate to mix.",
])
def test_tapping_to_mix_is_a_shake(sentence):
    assert _ops(sentence) == [("shake",)]


@pytest.mark.parametrize("verb", ["gets", "receives", "is given"])
def test_a_run_sheet_line_that_ends_on_its_verb_goes_on_below(verb):
    """ "08:30 seed ... into columns 1-11; col 12 gets" / "      50 ul medium only": the
    object is on the next line, under the blanked clock."""
    text = ("Caspase run\n\n08:30  seed 50 ul of cells into columns 1-11; col 12 " + verb +
            "\n       50 ul medium only\n08:40  add 50 ul of compound to all wells\n"
            "09:00  incubate 1 h at 37 C\n")
    steps = parse_protocol(text).instrument
    medium = steps[1]
    assert (medium.volume_ul, sorted(medium.target)) == (
        50.0, sorted(f"{row}12" for row in "ABCDEFGH"))
