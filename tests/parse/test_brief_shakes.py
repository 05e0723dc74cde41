""""Shake briefly, incubate 15 min": a shake that says it is short is a mix of its own before
a wait that stands still, not shaking during the wait (plateflow/parse/incubation.py,
lexicon/brief_shakes.yaml).  Our own sentences."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep, ShakeStep
from plateflow.parse import parse_protocol

TEXTS = [
    "Add 100 µL detection reagent to every well, shake briefly, incubate 15 min at room temp.",
    "Add 50 µL substrate to each well, shake for a few seconds, then incubate 30 min at 37 °C.",
    "Pipette 80 µL working reagent per well, shake the plate momentarily and incubate 1 h.",
]


@pytest.mark.parametrize("text", TEXTS)
def test_a_brief_shake_is_its_own_step(text: str) -> None:
    steps = parse_protocol(text).instrument
    shakes = [s for s in steps if isinstance(s, ShakeStep)]
    waits = [s for s in steps if isinstance(s, IncubateStep)]
    assert len(shakes) == 1 and len(waits) == 1
    assert waits[0].shake_rpm is None
    assert steps.index(shakes[0]) < steps.index(waits[0])


def test_a_shake_that_is_not_brief_is_the_waits() -> None:
    text = "Add 50 µL substrate to each well, shake and incubate 30 min at 37 °C."
    steps = parse_protocol(text).instrument
    assert not any(isinstance(s, ShakeStep) for s in steps)
