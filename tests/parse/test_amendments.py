"""Amendments that change the printed steps (issue 13): a footnote marked on a quantity
("40 ul(a)" ... "(a) use 25 ul") and a section of changes keyed by step number ("Step 4:
6 washes instead of 3") give the run their value, and are no steps of their own."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol

_TITLE = "Peroxidase activity in tissue extracts\n\n"


@pytest.mark.parametrize("note, volume", [
    ("(a) Extracts are dilute: use 60 ul, not 40.", 60),
    ("(a) If the extract is cloudy, spin it first; pipette 30 ul here instead, so that the\n"
     "    wells hold 130 ul in all.", 30),
    ("(a) Change to 45 ul for the 2024 kit lot.", 45),
])
def test_a_footnote_changes_the_volume_it_marks(note, volume):
    text = (_TITLE + "1. Add 40 ul(a) extract to each well.\n"
            "2. Add 100 ul substrate to each well.\n"
            "3. Incubate 15 min at 25 C.\n"
            "4. Read at 420 nm.\n\n----\n" + note + "\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, ReadStep]
    assert steps[0].volume_ul == volume
    assert "(a)" not in steps[0].reagent


@pytest.mark.parametrize("note, seconds", [
    ("(b) Activity is low in liver: extend to 45 min.", 2700),
    ("(b) For the high-activity extracts 5 min is enough.", 300),
    ("(b) Use 1 h with the new substrate lot.", 3600),
])
def test_a_footnote_changes_the_time_it_marks(note, seconds):
    text = (_TITLE + "1. Add 40 ul extract to each well.\n"
            "2. Add 100 ul substrate to each well.\n"
            "3. Incubate 15 min(b) at 25 C.\n"
            "4. Read at 420 nm.\n\n" + note + "\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, ReadStep]
    assert steps[2].duration_s == seconds
    assert steps[2].temperature_c == 25


def test_a_footnote_with_two_values_of_the_kind_leaves_the_step_as_written():
    text = (_TITLE + "1. Add 40 ul(a) extract to each well.\n"
            "2. Read at 420 nm.\n\n(a) Use 20 ul or 60 ul, as the extract allows.\n")
    steps = parse_protocol(text).instrument
    assert steps[0].volume_ul == 40


_KIT = (_TITLE + "Kit procedure\n"
        "  1. Add 100 µL sample to each well, 1 h at RT.\n"
        "  2. Wash 3 x 300 µL wash buffer.\n"
        "  3. Add 100 µL conjugate, 30 min at RT.\n"
        "  4. Wash 3 x 300 µL.\n"
        "  5. Add 100 µL substrate, 10 min at RT.\n"
        "  6. Read at 450 nm.\n\n")


@pytest.mark.parametrize("changes", [
    "Our changes to the kit:\n - Steps 2 and 4: 5 washes of 350 µL instead of 3 x 300.\n"
    " - Step 3: conjugate for 45 min, not 30 min, on the shaker at 500 rpm.\n"
    " - Step 6: read 450 nm with 620 nm reference.\n",
    "MODIFICATIONS (these win over the kit)\n - Step 2-4: 5 x 350 µL wash buffer.\n"
    " - Step 3: 45 min at RT on the plate shaker at 500 rpm (the kit's 30 min is too short).\n"
    " - Step 6: add a 620 nm reference.\n",
    "Deviations from the kit protocol\n - Steps 2, 4: use 5 washes and 350 µL.\n"
    " - Step 3: do not use the kit's plate sealer. Incubate 45 min, shaking at 500 rpm.\n"
    " - Step 6: 450 nm, reference 620 nm.\n",
])
def test_a_section_of_changes_amends_the_numbered_steps(changes):
    steps = parse_protocol(_KIT + changes).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, WashStep, DispenseStep,
                                        IncubateStep, WashStep, DispenseStep, IncubateStep,
                                        ReadStep]
    washes = [s for s in steps if isinstance(s, WashStep)]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(5, 350), (5, 350)]
    assert steps[4].duration_s == 2700
    assert steps[4].shake_rpm == 500
    assert steps[1].duration_s == 3600 and steps[7].duration_s == 600
    assert steps[8].wavelength_nm == 450 and steps[8].reference_nm == [620]


def test_a_section_of_changes_naming_a_step_the_text_lacks_changes_nothing():
    text = _KIT + "Changes:\n - Step 9: 20 min at 37 C.\n"
    steps = parse_protocol(text).instrument
    waits = [s.duration_s for s in steps if isinstance(s, IncubateStep)]
    assert waits[:3] == [3600, 1800, 600]
    assert [(s.repeats, s.volume_ul) for s in steps if isinstance(s, WashStep)] == [(3, 300)] * 2
