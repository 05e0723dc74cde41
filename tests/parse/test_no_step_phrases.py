"""Verbless clauses whose words are no step: a hurry said as a comparison ("as fast as you
can": no modal remark) and a time that bounds an analysis ("slope from 5-25 min": no wait).
Lines written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol

_RUN = "1. Add 50 uL substrate to each well.\n2. Read at 405 nm every 1 min for 30 min.\n{line}\n"


@pytest.mark.parametrize("line", [
    "3. 100 uL stop buffer into all wells, as fast as you can.",
    "3. 100 uL stop buffer to every well as quickly as possible",
    "3. then 100 uL stop buffer per well - as soon as you are able",
])
def test_a_hurry_is_no_modal_remark(line: str) -> None:
    doses = [s for s in parse_protocol(_RUN.format(line=line)).instrument
             if isinstance(s, DispenseStep)]
    assert [(d.reagent, d.volume_ul) for d in doses][-1] == ("stop buffer", 100)


@pytest.mark.parametrize("line", [
    "   - slope from 3-20 min, linear part only",
    "   - rate from the first 10 min only",
    "Initial rate over 2 to 8 min.",
    "   - fit the linear range 4-12 min",
])
def test_an_analysis_window_is_no_wait(line: str) -> None:
    steps = parse_protocol(_RUN.format(line=line)).instrument
    assert not any(isinstance(s, IncubateStep) for s in steps)


@pytest.mark.parametrize("line", [
    "3. 15 min at room temperature, then read again.",
    "3. 30 min RT in the dark",
])
def test_a_plain_verbless_wait_stays_a_wait(line: str) -> None:
    steps = parse_protocol(_RUN.format(line=line)).instrument
    assert any(isinstance(s, IncubateStep) for s in steps)

