""""Put 200 µL of X into A1, A2 and A3": a volume put into wells named by their coordinates is
an addition, like "into the wells" (plateflow/parse/read_liquids.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench

START = "1. Pipette 100 µL of buffer into wells B1-G3.\n"


@pytest.mark.parametrize("line, volume, wells", [
    ("2. Put 200 µL kojic acid into A1, A2 and A3.", 200, {"A1", "A2", "A3"}),
    ("2. Put 50 µl of the top standard in H1 and H2.", 50, {"H1", "H2"}),
    ("2. Put 150 uL inhibitor 1 mM into A1-A3.", 150, {"A1", "A2", "A3"}),
])
def test_the_put_is_a_dispense(line, volume, wells):
    steps = to_bench(parse_protocol(START + line + "\n3. Read at 405 nm.\n"))["instrument"]
    assert [s["op"] for s in steps] == ["dispense", "dispense", "read"]
    assert steps[1]["volume_ul"] == volume and set(steps[1]["wells"]) == wells


def test_putting_the_plate_is_no_dispense():
    steps = parse_protocol(START + "2. Put the plate into the reader and read at 405 nm.\n")
    assert [s.op for s in steps.instrument] == ["dispense", "read"]
