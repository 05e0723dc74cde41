"""Steps named by their action noun, purposes that name a step, passives behind relative
clauses and deck temperatures (issue 13, robot reports and methods sections)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, RemoveStep
from plateflow.parse import parse_protocol
from plateflow.parse.nominal_steps import purpose_step, verbal_step

TITLE = "Cell assay\n\n"
FIRST = "1. Add 100 µL of medium to each well.\n"


def _steps(text: str):
    return parse_protocol(TITLE + FIRST + text).instrument


@pytest.mark.parametrize("text, expected", [
    ("Removal of the spent medium from the wells.", "Remove the spent medium from the wells."),
    ("Then, addition of 20 µL dye to each well", "Then, Add 20 µL dye to each well"),
    ("Dilution of the stock in PBS", "Dilute the stock in PBS"),
    ("Aspiration of the supernatant from all wells", "Aspirate the supernatant from all wells"),
    ("Dilution buffer is kept cold.", "Dilution buffer is kept cold."),  # a liquid's name
    ("The removal step is optional.", "The removal step is optional."),
])
def test_a_leading_action_noun_is_its_verb(text, expected):
    assert verbal_step(text) == expected


@pytest.mark.parametrize("text, op", [
    ("2. Removal of the culture medium from all wells by aspiration.", RemoveStep),
    ("2. Addition of 25 µL of lysis reagent to each well.", DispenseStep),
    ("2. Distribution of 30 µL substrate into the wells with the robot.", DispenseStep),
])
def test_nominal_plate_steps(text, op):
    steps = _steps(text)
    assert len(steps) == 2 and isinstance(steps[1], op)


@pytest.mark.parametrize("text", [
    "2. Preparation of the detection mix in a 15 mL tube.",
    "2. Dilution of the antibody 1:500 in blocking buffer.",
    "2. Reconstitution of the lyophilised standard with 1 mL water.",
])
def test_nominal_preparation_is_manual(text):
    protocol = parse_protocol(TITLE + FIRST + text)
    assert len(protocol.instrument) == 1 and protocol.manual


@pytest.mark.parametrize("text, reagent", [
    ("2. Return the plate to the heater block for the addition of the inhibitor series.",
     "inhibitor series"),
    ("2. Move the plate back onto deck slot 2 for addition of the compound dilutions.",
     "compound dilutions"),
    ("2. Place the plate on the cold block before the addition of the stop reagent.",
     "stop reagent"),
])
def test_a_purpose_names_a_dispense(text, reagent):
    steps = _steps(text)
    assert isinstance(steps[-1], DispenseStep) and reagent in steps[-1].reagent


def test_a_purpose_of_the_same_verb_adds_no_step():
    assert purpose_step("Add 10 µL of X for the addition of a control.") == \
        "Add 10 µL of X for the addition of a control."


@pytest.mark.parametrize("text, reagent", [
    ("2. Standards (column 1 of the plate that is kept on the cold block) were dispensed with "
     "the P20.", "Standards"),
    ("2. The buffer in the reservoir which is kept at 4 °C is added to every well.", "buffer"),
    ("2. Controls for the plate that is held on slot 3 are pipetted into row H.", "Controls"),
])
def test_a_passive_in_a_relative_clause_is_not_the_step(text, reagent):
    steps = _steps(text)
    assert isinstance(steps[-1], DispenseStep) and steps[-1].reagent.startswith(reagent)


@pytest.mark.parametrize("text", [
    "2. Putting the plate back on the temperature module and maintained at 25 °C.",
    "2. The plate goes back to deck slot 4 at 22 °C.",
    "2. Plate placed on the heater block, held at 30 °C.",
])
def test_a_deck_temperature_without_a_time_is_no_incubation(text):
    assert not any(isinstance(s, IncubateStep) for s in _steps(text))


def test_a_deck_incubation_with_a_time_stays():
    steps = _steps("2. Incubate the plate on the temperature module at 37 °C for 30 min.")
    assert isinstance(steps[-1], IncubateStep) and steps[-1].duration_s == 1800
