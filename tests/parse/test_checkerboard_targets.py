"""A titration that sends each liquid to its own rows or columns (parse/clauses.py): "100 µL
of X into rows A to G; 100 µL PBS into row H" is two dispenses with their own wells, the
second one's verb left out after the semicolon."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.clauses import split_clauses


def dispenses(line: str) -> list[dict]:
    text = f"Titration\n\n1. {line}\n2. Incubate overnight at 4 °C.\n"
    return [s for s in to_bench(parse_protocol(text))["instrument"] if s["op"] == "dispense"]


@pytest.mark.parametrize(("line", "first", "second"), [
    ("Add 100 µL of capture antibody to rows A to G; 100 µL PBS to row H.", 84, 12),
    ("Coating: 100 µL of the row's antibody dilution into every well of rows A-F; "
     "100 µL of coating buffer into rows G and H.", 72, 24),
    ("Pipette 50 µL antigen into columns 1, 3, 5, 7, 9 and 11; 50 µL of diluent into "
     "columns 2, 4, 6, 8, 10 and 12.", 48, 48),
    ("Dispense 100 µL capture antibody into wells A1-D12; 100 µL of blocking buffer into the "
     "wells of rows E-H.", 48, 48),
])
def test_a_second_liquid_after_a_semicolon_is_a_dispense_of_its_own(line, first, second):
    steps = dispenses(line)
    assert [len(s["wells"]) for s in steps] == [first, second]
    assert not set(steps[0]["wells"]) & set(steps[1]["wells"])


@pytest.mark.parametrize("line", [
    "Pipette 100 µL substrate into each well; 50 µL for half-area plates.",
    "Add 100 µL of conjugate to each well; 100 µL is enough for one strip.",
    "Add 50 µL of sample to the wells; use 25 µL when the sample is scarce.",
])
def test_a_semicolon_without_a_new_destination_does_not_cut(line):
    pieces = split_clauses(line)
    assert not any(p.lstrip().startswith(("50 µL for", "100 µL is")) for p in pieces)
    assert len(dispenses(line)) == 1
