"""A lead time opening a terse line ("45 min before harvest: ...") says when, not "describes".

"45 min before harvest: 10 uL 10X lysis buffer into E2-G2 (max release), 37 C, 45 min" was
dropped (its "before" read as descriptive text), so the max-release wells got no lysis
buffer; the line is a dispense into those wells and its incubation.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.lead_times import without_lead_time

_BEFORE = "Cell assay\n\nAdd 100 uL of medium to each well.\nIncubate for 1 hour at 37 C.\n"


@pytest.mark.parametrize(("line", "volume", "wells", "seconds"), [
    ("45 min before harvest: 10 uL 10X lysis buffer into E2-G2 (max release), 37 C, 45 min",
     10.0, ["E2", "F2", "G2"], 2700.0),
    ("About 30 min ahead of the read; 15 uL lysis solution into B11-D11, 37 C, 30 min",
     15.0, ["B11", "C11", "D11"], 1800.0),
    ("1 h prior to the spin, 20 uL of 9% Triton X-100 into wells H10-H12; 37 C, 1 h",
     20.0, ["H10", "H11", "H12"], 3600.0),
    ("Before harvest: 5 uL digitonin into A1-A3, 37 C, 30 min",
     5.0, ["A1", "A2", "A3"], 1800.0),
])
def test_a_lead_timed_terse_line_is_a_dispense_and_its_wait(
        line: str, volume: float, wells: list[str], seconds: float) -> None:
    steps = parse_protocol(f"{_BEFORE}{line}\n").instrument
    dispense, wait = steps[2], steps[3]
    assert dispense.op == "dispense" and dispense.volume_ul == volume
    assert dispense.target == wells
    assert wait.op == "incubate" and wait.duration_s == seconds and wait.temperature_c == 37.0


@pytest.mark.parametrize(("clause", "rest"), [
    ("45 min before harvest: 10 uL X into E2-G2", "10 uL X into E2-G2"),
    ("2 h prior to the read, 5 uL Y into A1", "5 uL Y into A1"),
    ("ahead of lysis; 20 uL Z into B2", "20 uL Z into B2"),
    ("Store before use: 4 C", "Store before use: 4 C"),  # no lead: "store" opens it
    ("10 uL X into E2-G2 before the read", "10 uL X into E2-G2 before the read"),
])
def test_without_lead_time(clause: str, rest: str) -> None:
    assert without_lead_time(clause) == rest


def test_a_description_after_a_lead_stays_no_step() -> None:
    steps = parse_protocol(f"{_BEFORE}Before use, the buffer is stable for 10 days at 4 C.\n"
                           ).instrument
    assert [s.op for s in steps] == ["dispense", "incubate"]
