"""Robot-oriented text (issue 13): labware and pipettes are context, tolerances are the
value, and shaking stated anywhere in a sentence belongs to its incubation."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ShakeStep
from plateflow.model.quantities import Range
from plateflow.parse import parse_protocol
from plateflow.parse.labware import is_labware

TITLE = "Assay\n\n"
FIRST = "Add 5 µL of sample to each well.\n"


def _steps(text: str):
    return parse_protocol(TITLE + text).instrument


@pytest.mark.parametrize("setup", [
    "Load a Corning 384-well flat-bottom plate into slot 3.",
    "Place the 96 well plate on the temperature module.",
    "Put a new tip rack in slot 4.",
    "Load the P300 multichannel pipette on the left mount.",
])
def test_labware_set_up_is_no_dispense(setup):
    steps = _steps(f"{setup}\nAdd 20 µL of buffer to each well.")
    assert [s.reagent for s in steps if isinstance(s, DispenseStep)] == ["buffer"]


@pytest.mark.parametrize("text, reagent, wells", [
    ("Using the P300 multichannel, add 20 µL of buffer to each well.", "buffer", None),
    ("With the P20 single-channel pipette, dispense 5 µL of sample into wells A1-A3.", "sample",
     ["A1", "A2", "A3"]),
    ("Using a multichannel pipette, add 100 µL of TMB to each well.", "TMB", None),
])
def test_an_opening_instrument_phrase_leaves_the_step(text, reagent, wells):
    (step,) = _steps(text)
    assert isinstance(step, DispenseStep) and step.reagent == reagent
    assert step.target == (wells or "all")


@pytest.mark.parametrize("phrase, labware", [
    ("a Corning 384-well flat-bottom plate", True), ("the P300 multichannel pipette", True),
    ("P20", True), ("the 12 well reservoir", True), ("stop solution", False),
    ("plate sealer", False), ("wash buffer", False), ("detection reagent", False),
])
def test_labware_names_come_from_the_word_table(phrase, labware):
    assert is_labware(phrase) is labware


@pytest.mark.parametrize("text, field, value", [
    ("Incubate 1 h at 37 ± 1 °C on a shaker at 500 ± 50 rpm.", "shake_rpm", 500),
    ("Incubate 1 h at 37 ± 1 °C on a shaker at 500 ± 50 rpm.", "temperature_c", 37),
    ("Incubate for 30 ± 5 min.", "duration_s", 1800),
    ("Incubate 2 h at 25+-2 °C with shaking at 450 ± 25 rpm.", "temperature_c", 25),
    ("Incubate 2 h at 25+-2 °C with shaking at 450 +/- 25 rpm.", "shake_rpm", 450),
])
def test_a_tolerance_is_not_the_value(text, field, value):
    incubation = next(s for s in _steps(FIRST + text) if isinstance(s, IncubateStep))
    found = getattr(incubation, field)
    # a time's tolerance makes the range it allows, around the value (test_time_tolerances)
    assert (found.nominal if isinstance(found, Range) else found) == value


def test_a_volume_with_a_tolerance_keeps_its_liquid():
    (step,) = _steps("Add 100 ± 5 µL of buffer to each well.")
    assert step.volume_ul == 100 and step.reagent == "buffer"


@pytest.mark.parametrize("text, rpm", [
    ("On an orbital shaker (450 rpm), incubate the plate for 2 h at room temperature.", 450),
    ("Incubate for 1 hour at 37 °C and shake at 700 rpm.", 700),
    ("Cover the plate, place it on a plate shaker set to 600 rpm and incubate 45 min.", 600),
    ("With gentle agitation, incubate the plate for 1 h at 25 °C.", None),
])
def test_shaking_anywhere_in_the_sentence_belongs_to_its_incubation(text, rpm):
    steps = _steps(FIRST + text)
    assert not any(isinstance(s, ShakeStep) for s in steps)
    (incubation,) = [s for s in steps if isinstance(s, IncubateStep)]
    assert incubation.shake_rpm == rpm
    if rpm is None:
        assert any("shaking speed" in w for w in incubation.warnings)


def test_no_shaking_stays_no_shaking():
    steps = _steps(FIRST + "Incubate 1 h at 25 °C without shaking.")
    (incubation,) = [s for s in steps if isinstance(s, IncubateStep)]
    assert incubation.shake_rpm is None and not incubation.warnings


@pytest.mark.parametrize("text, reagent, wells", [
    ("Transfer 180 µL of assay diluent out of column 3 of the 12-well reservoir into wells A1-H1.",
     "assay diluent", 8),
    ("Transfer 50 µL of TMB from the reservoir into all wells.", "TMB", None),
    ("Transfer 14 µL of positive control from A2 on tube rack 1 to well G3.", "positive control",
     1),
    ("Move 30 µl of calibrator from the stock tube into wells C1 and C2.", "calibrator", 2),
])
def test_a_transfer_from_a_reservoir_or_tube_is_a_dispense(text, reagent, wells):
    (step,) = _steps(text)
    assert isinstance(step, DispenseStep) and step.reagent.startswith(reagent)
    assert (len(step.target) if isinstance(step.target, list) else None) == wells


def test_a_transfer_between_plate_wells_stays_a_transfer():
    steps = _steps("Add 100 µL of sample to wells A1-A12.\n"
                   "Transfer 50 µL from wells A1-A12 to wells B1-B12.")
    assert steps[-1].op == "transfer"


@pytest.mark.parametrize("unit", [
    "Transfer 50 µL of stop solution to all wells in column {}.",
    "Add 50 µl stop solution to column {}.",
    "Dispense 50 µL of stop solution into the wells of column {}.",
])
def test_one_dispense_written_column_by_column_is_one_step(unit):
    text = "Add 100 µL of sample to each well.\n" + "\n".join(unit.format(c) for c in (1, 2, 3))
    steps = _steps(text)
    assert len(steps) == 2 and len(steps[1].target) == 24


def test_different_liquids_column_by_column_stay_apart():
    steps = _steps("Add 100 µL of sample to each well.\nAdd 50 µL of buffer A to column 1.\n"
                   "Add 50 µL of buffer B to column 2.")
    assert len(steps) == 3
