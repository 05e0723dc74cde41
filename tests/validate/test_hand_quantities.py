"""A quantity of a sentence that became a hand step ("spin the plate for 2 minutes at 1000
rpm") is in the robot's pause for the person: the warning says it became that pause, where
it said the value was used by no step (review23 F12)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import HandStep
from plateflow.parse import parse_protocol
from plateflow.validate.accounting import check_accounting

_TEXT = """Simple ELISA

1. Add 100 µL of sample diluent to each well.
2. Incubate 1 hour at room temperature.
3. Wash the plate 3 times with 300 µL of wash buffer.
{hand}
5. Add 100 µL of TMB substrate to each well and incubate 15 minutes.
6. Read the absorbance at 450 nm.
"""


@pytest.mark.parametrize(("hand", "values"), [
    ("4. Spin the plate for 2 minutes at 1000 rpm to remove bubbles.",
     ["2 minutes", "1000 rpm"]),
    ("4. Invert and blot the plate on paper towels for 10 s.", ["10 s"]),
    ("4. Robot will pause for 2 minutes for the user to tap the plate dry on paper towels.",
     ["2 minutes"]),
])
def test_a_quantity_of_a_hand_step_is_said_to_be_in_its_pause(hand, values):
    text = _TEXT.format(hand=hand)
    protocol = parse_protocol(text)
    assert isinstance(protocol.instrument[3], HandStep), [s.op for s in protocol.instrument]
    findings, _ = check_accounting(text, protocol)
    said = [f for f in findings if f.location.line == 6]
    assert len(said) == len(values)
    for finding, value in zip(said, values, strict=True):
        assert f"'{value}' in '{hand[3:]}' became part of the hand pause of step [4]" \
            in finding.message
        assert "no step" not in finding.message and finding.location.step == 3
        assert finding.severity == "warning"  # the robot does not time it: a person checks
