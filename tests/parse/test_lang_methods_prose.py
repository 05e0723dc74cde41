"""Methods-section prose in the past tense (issue 13, finding F8): one paragraph, passive
clauses joined by "and", washes in a fronted phrase, "after which" before the next step."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, WashStep, _Step
from plateflow.parse import parse_protocol

COATING = ("Methods\n\nPlates were coated overnight at 4 °C with 100 µL per well of capture "
           "antibody. ")


def _steps(sentence: str) -> list[_Step]:
    return parse_protocol(COATING + sentence).instrument[2:]  # after the coating and its wait


def _summary(steps: list[_Step]) -> list[tuple]:
    out = []
    for step in steps:
        if isinstance(step, WashStep):
            out.append(("wash", step.repeats, step.reagent))
        elif isinstance(step, DispenseStep):
            out.append(("dispense", step.volume_ul, step.reagent))
        elif isinstance(step, IncubateStep):
            out.append(("incubate", getattr(step.duration_s, "nominal", step.duration_s)))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("sentence, expected", [
    ("Wells were washed twice with TBST and free sites were blocked with 250 µL of 3% milk "
     "for 2 h at 37 °C.",
     [("wash", 2, "TBST"), ("dispense", 250, "3% milk"), ("incubate", 7200)]),
    ("The plate was rinsed three times with PBS and 50 µL of conjugate was added to each well.",
     [("wash", 3, "PBS"), ("dispense", 50, "conjugate")]),
    ("Plates were washed four times with PBST (250 µL per well) and non-specific binding was "
     "blocked with 150 µL of 2% casein for 1 h.",
     [("wash", 4, "PBST"), ("dispense", 150, "2% casein"), ("incubate", 3600)]),
])
def test_and_before_a_new_passive_clause_is_a_clause_boundary(sentence, expected):
    assert _summary(_steps(sentence)) == expected


@pytest.mark.parametrize("sentence, expected", [
    ("Following four washes with TBST, 100 µL of substrate was added.",
     [("wash", 4, "TBST"), ("dispense", 100, "substrate")]),
    ("After two rinses with PBS, 50 µL of HRP conjugate was added to each well.",
     [("wash", 2, "PBS"), ("dispense", 50, "HRP conjugate")]),
    ("After washing the plate three times with wash buffer, 100 µL TMB was added and "
     "incubated for 15 min.",
     [("wash", 3, "wash buffer"), ("dispense", 100, "TMB"), ("incubate", 900)]),
    ("After a final five washes with PBST, 100 µL of TMB substrate was added.",
     [("wash", 5, "PBST"), ("dispense", 100, "TMB substrate")]),
])
def test_counted_washes_in_a_fronted_phrase_are_a_wash_step(sentence, expected):
    assert _summary(_steps(sentence)) == expected


@pytest.mark.parametrize("text, repeats", [
    ("The plates were washed three times with PBST. Following three washes with PBST, 100 µL "
     "of conjugate was added.", 3),
    ("Wash the plate 3 times with PBST. After three washes, add 100 µL of conjugate.", 3),
    ("Rinse the wells twice with PBS. After two rinses, 100 µL of conjugate was added.", 2),
    ("Wash the plate 3 times with PBST. After 2 more washes with PBST, add 100 µL of "
     "conjugate.", 5),  # more washes: counted on
])
def test_a_fronted_phrase_right_after_its_wash_refers_to_it(text, repeats):
    steps = _steps(text)
    assert [s.op for s in steps] == ["wash", "dispense"]
    assert steps[0].repeats == repeats and steps[1].reagent == "conjugate"


@pytest.mark.parametrize("sentence, stop_volume", [
    ("100 µL of TMB was added and the plate was incubated for 10 min, after which the reaction "
     "was stopped with 50 µL of 1 M HCl.", 50),
    ("TMB (100 µL) was added for 15 min in the dark, following which the reaction was stopped "
     "with 100 µL of 2 M H2SO4.", 100),
    ("Substrate (100 µL) was added for 20 min, after which the colour reaction was stopped "
     "with 50 µL of 1 N sulfuric acid.", 50),
])
def test_after_which_opens_the_next_step(sentence, stop_volume):
    steps = _steps(sentence)
    assert [s.op for s in steps] == ["dispense", "incubate", "dispense"]
    assert steps[-1].volume_ul == stop_volume


@pytest.mark.parametrize("sentence, repeats", [
    ("After incubation, the wells were washed three times with PBST.", 3),
    ("Once the coating was complete, plates were washed twice with PBS.", 2),
    ("After blocking, plates were washed four times with PBST.", 4),
])
def test_a_fronted_time_phrase_before_a_passive_step(sentence, repeats):
    (wash,) = _steps(sentence)
    assert isinstance(wash, WashStep) and wash.repeats == repeats
