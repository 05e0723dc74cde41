"""A volume taken up with the pipette and then added is one dispense (issue 13, "a volume
stays with its liquid"): "remove 100 µL/well with the multichannel and add to the wells"."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, RemoveStep
from plateflow.parse import parse_protocol
from plateflow.parse.pickups import is_pickup_before_dispense, reservoir_liquid


def _steps(sentence: str):
    text = f"1. Add 100 µL of medium to all wells.\n2. {sentence}\n" \
           "3. Incubate 30 min at 37 °C.\n4. Read at 595 nm.\n"
    return parse_protocol(text).instrument


@pytest.mark.parametrize("sentence, liquid, volume", [
    ("Pour the cells into the reservoir, remove 100 µL/well with the multichannel and add "
     "to the wells.", "cells", 100),
    ("Put the bead suspension in a trough, aspirate 50 µL per well with the 8-channel "
     "pipette and dispense into the plate.", "bead suspension", 50),
    ("Fill the reservoir with conjugate, withdraw 75 µL per well with the multipipette and "
     "add to the coated wells.", "conjugate", 75),
])
def test_a_take_up_then_add_is_one_dispense_of_that_volume(sentence, liquid, volume):
    steps = _steps(sentence)
    assert not any(isinstance(s, RemoveStep) for s in steps)
    second = [s for s in steps if isinstance(s, DispenseStep)][1]
    assert second.reagent == liquid and second.volume_ul == volume


@pytest.mark.parametrize("clause, clauses", [
    ("remove 50 µL from each well", ["remove 50 µL from each well", "add to the next well"]),
    ("aspirate 100 µL", ["aspirate 100 µL", "add 100 µL fresh medium"]),
    ("remove 100 µL/well", ["remove 100 µL/well", "discard it"]),
    ("remove the medium", ["remove the medium", "add to the wells"]),
])
def test_what_is_no_pickup(clause, clauses):
    assert not is_pickup_before_dispense(clause, clauses)


def test_the_reservoir_liquid_is_the_last_one_put_there():
    assert reservoir_liquid("Fill the trough with TMB, then ") == "TMB"
    assert reservoir_liquid("Rock the plate, ") == ""
