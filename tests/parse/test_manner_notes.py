"""A note that says how an addition is done is no step (issue 13: blind set m): "pipette
gently, no bubbles" after the addition is its manner, not another addition."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol


@pytest.mark.parametrize("line", [
    "- 20 µL inhibitor, pipette slowly, avoid bubbles",
    "- add 20 µL inhibitor; pipette gently without air bubbles",
    "- 20 µl inhibitor, pipet very carefully against the well wall",
])
def test_a_pipetting_manner_after_the_addition_is_no_addition(line):
    text = f"steps\n- 80 µL enzyme mix into the wells\n{line}\n- read at 340 nm\n"
    steps = parse_protocol(text).instrument
    assert [(s.op, getattr(s, "volume_ul", None)) for s in steps] == [
        ("dispense", 80.0), ("dispense", 20.0), ("read", None)]
