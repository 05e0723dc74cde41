""""Oscillate" and "vibrate" the plate (translated kit inserts) are shakes, not waits
(plateflow/parse/verbs.py ACTIONS).  Our own sentences."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep, ShakeStep
from plateflow.parse import parse_protocol

CASES = [
    ("Add 100 µL reagent to each well, then oscillate the plate 20 s.", 20, None),
    ("Add 50 µL of stain per well. Oscillate for 1 min at 500 rpm.", 60, 500),
    ("Pipette 20 µL sample per well and vibrate the plate on the mixer for 30 s.", 30, None),
]


@pytest.mark.parametrize(("text", "seconds", "rpm"), CASES)
def test_oscillating_the_plate_is_a_shake(text: str, seconds: float, rpm: float | None) -> None:
    steps = parse_protocol(text).instrument
    shakes = [s for s in steps if isinstance(s, ShakeStep)]
    assert len(shakes) == 1 and not any(isinstance(s, IncubateStep) for s in steps)
    assert shakes[0].duration_s == seconds
    assert shakes[0].speed_rpm == rpm
