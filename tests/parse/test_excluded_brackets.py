"""A bracket after "except" names the wells left out, not the destination: "into every well
except the substrate blanks (col 12)" is every well but column 12.  Lines written for these
tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("line, left_out", [
    ("Add 40 uL enzyme into every well except the substrate blanks (col 12).",
     [f"{r}12" for r in "ABCDEFGH"]),
    ("Pipette 25 uL diluent to all wells except the blank wells (H11, H12).", ["H11", "H12"]),
    ("Dispense 100 uL conjugate to every well, excluding the NSB wells (A1-A2).", ["A1", "A2"]),
])
def test_a_bracket_after_except_names_the_wells_left_out(line: str, left_out: list[str]) -> None:
    dose = next(s for s in parse_protocol(line + "\n").instrument if isinstance(s, DispenseStep))
    assert not isinstance(dose.target, list)  # not "the bracket's wells only"
    assert sorted(dose.target.exclude) == sorted(left_out)
