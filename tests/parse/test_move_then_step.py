"""A plate move to a deck place is no step, but what the same sentence does next is."""

import pytest

from plateflow.model.protocol import DispenseStep, RemoveStep
from plateflow.parse import parse_protocol

HEAD = "Assay\n\nProcedure\n1. Add 40 µL of assay buffer to each well.\n"


@pytest.mark.parametrize("text, kind", [
    ("2. Bring the plate onto the magnet module and then remove the supernatant.", RemoveStep),
    ("2. Carry the plate to slot 4, then add 20 µL of detection mix to each well.", DispenseStep),
    ("2. Return the plate onto the deck position and then dispense 30 µL of stop buffer.",
     DispenseStep),
])
def test_the_step_after_a_move_is_kept(text, kind):
    steps = parse_protocol(HEAD + text).instrument
    assert len(steps) == 2 and isinstance(steps[-1], kind)


def test_a_move_alone_is_no_step():
    steps = parse_protocol(HEAD + "2. Move the plate to the heater-shaker module.").instrument
    assert len(steps) == 1
