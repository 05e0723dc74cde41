"""Line structure and remarks (issue 13): hyphenated quantities, labels in capitals that
open a note, and remarks that name the role of the liquid just added."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.quantities import find_durations, find_volumes

TITLE = "Assay\n\n"


def _steps(text: str):
    return parse_protocol(TITLE + text).instrument


@pytest.mark.parametrize("text, seconds", [
    ("a 60-min incubation", 3600), ("a 2-hour incubation", 7200), ("a 5-s shake", 5),
    ("after a 10-minute wash", 600), ("1-2 h", None),
])
def test_a_hyphen_between_number_and_unit_is_still_a_duration(text, seconds):
    (hit,) = find_durations(text)
    if seconds is None:
        assert (hit.value.min, hit.value.max) == (3600, 7200)  # a range stays a range
    else:
        assert hit.value == seconds


def test_a_hyphenated_volume_is_a_volume():
    assert [h.value for h in find_volumes("dispense 50-µL aliquots")] == [50]


@pytest.mark.parametrize("note", [
    "NOTES This is only a reminder. Pipet away any bubbles.",
    "IMPORTANT Keep the plate covered. Add more dye if the signal is weak.",
    "CAUTION The acid is corrosive. Pipette it slowly.",
])
def test_a_label_in_capitals_opens_a_note_that_makes_no_step(note):
    steps = _steps(f"1. Add 100 µL of buffer to each well of the plate\n{note}\n"
                   "2. Read at 450 nm.")
    assert [s.op for s in steps] == ["dispense", "read"]


@pytest.mark.parametrize("text, role", [
    ("Add 100 µL of PBS to wells A1 and A2. This is your blank.", "blank"),
    ("Pipette 50 µl of diluent into column 1. These wells serve as the background.", "blank"),
    ("1. Add 100 µL of buffer to well H12\nNOTE This well is the negative control.", "control"),
    ("Add 20 µL of the 10 ng/mL solution to wells A3-A4. They are the standards.", "standard"),
])
def test_a_remark_names_the_role_of_the_liquid_just_added(text, role):
    steps = _steps(text)
    dispense = next(s for s in steps if isinstance(s, DispenseStep))
    assert dispense.reagent.endswith(f"({role})")
    assert len([s for s in steps if isinstance(s, DispenseStep)]) == 1


def test_a_hyphenated_incubation_in_prose_is_read():
    steps = _steps("Add 40 µL of capture beads to each well.\nThe wells then undergo a 45-min "
                   "incubation at 800 rpm.")
    incubation = next(s for s in steps if isinstance(s, IncubateStep))
    assert incubation.duration_s == 2700 and incubation.shake_rpm == 800


@pytest.mark.parametrize("text, op, field, value", [
    ("Perform a 30 min incubation at 37 °C.", "incubate", "duration_s", 1800),
    ("Carry out three washes with 200 µL PBS.", "wash", "repeats", 3),
    ("The plate then undergoes a 2-hour incubation at room temperature.", "incubate",
     "duration_s", 7200),
    ("Perform 4 wash cycles with 300 µL buffer.", "wash", "repeats", 4),
    ("Allow a 10 minute incubation in the dark.", "incubate", "dark", True),
])
def test_a_light_verb_with_a_step_noun_is_that_step(text, op, field, value):
    steps = _steps("Add 50 µL of beads to each well.\n" + text)
    assert [s.op for s in steps] == ["dispense", op]
    assert getattr(steps[1], field) == value


@pytest.mark.parametrize("text", [
    "Do not wash.", "Allow the wash buffer to sit in the wells for 10 s.",
    "Never perform an incubation longer than 2 h.",
])
def test_a_denied_or_nominal_use_is_no_light_verb_step(text):
    from plateflow.parse.light_verbs import plain_step
    assert plain_step(text) == text


@pytest.mark.parametrize("text, seconds, celsius", [
    ("Add 100 µL of sample to each well and incubate the plate on the bench\n"
     "2.5 hours at room temperature.", 9000, 20),
    ("Add 100 µL of sample to each well, cover and incubate in the incubator at\n"
     "37.5 C for one hour.", 3600, 37.5),
    ("1. Add 100 µL of sample to each well and let the plate stand on the bench\n"
     "30 min at room temperature.", 1800, 20),
])
def test_a_wrapped_line_that_opens_with_a_quantity_continues_its_sentence(text, seconds,
                                                                          celsius):
    steps = _steps(text + "\n2. Read at 450 nm.")
    assert [s.op for s in steps] == ["dispense", "incubate", "read"]
    assert steps[1].duration_s == seconds
    assert resolve(steps[1].temperature_c) == celsius
