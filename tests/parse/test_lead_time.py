"""A lead time fronted without a comma ("45 min before fixing add 5 µL X to ..."): the time says
when the step starts against a later event, not a wait of its own, and the instruction after it
is the step (read_patterns._LEADING_SUB_BARE).  A time *after* an event is a wait and stays
with fronted_waits.  Our own sentences in several wordings."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol


def _steps(line: str):
    text = f"Procedure\n1. {line}\n2. Remove the medium from all wells.\n"
    return parse_protocol(text).instrument


@pytest.mark.parametrize("line, volume, wells", [
    ("45 min before fixing add 5 µL saponin to wells A1, A2 and A3.", 5, ["A1", "A2", "A3"]),
    ("One hour prior to the labelling pipette 20 µL inhibitor into wells B1 to B4.", 20,
     ["B1", "B2", "B3", "B4"]),
    ("2 h before staining dispense 15 µL of detergent into wells H10, H11 and H12.", 15,
     ["H10", "H11", "H12"]),
])
def test_the_instruction_after_a_lead_time_is_the_step(line: str, volume: float,
                                                       wells: list[str]) -> None:
    steps = _steps(line)
    assert [s.op for s in steps] == ["dispense", "remove"]
    first = steps[0]
    assert isinstance(first, DispenseStep)
    assert first.volume_ul == volume
    assert first.target == wells


def test_a_lead_time_is_no_wait() -> None:
    steps = _steps("30 min before staining add 10 µL digitonin to wells C1 and C2.")
    assert not any(s.op == "incubate" for s in steps)
