"""A transfer between whole lines of a 384-well plate ("from column 1 to column 2") moves all
16 rows (plateflow/parse/steps.py, ``build_transfer`` with the text's grid), not the eight
of a 96-well plate."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

RUN = ("Robot run on a 384-well plate\n\n1. Add 10 µL of buffer to columns 2-12, rows A-P.\n"
       "2. Add 15 µL of inhibitor to A1-P1.\n3. {step}\n4. Read fluorescence.\n")


@pytest.mark.parametrize("step, last", [
    ("Transfer 5 µL from column 1 to column 2, mix, and so on up to column 11.", "P11"),
    ("Take 5 µL from column 1 into column 2 and mix, and so on to column 6.", "P6"),
    ("Move 5 µL from column 1 to column 2.", "P2"),
])
def test_a_column_of_a_384_well_plate_has_sixteen_wells(step, last):
    transfer = parse_protocol(RUN.format(step=step)).instrument[2]
    assert transfer.op == "transfer"
    assert transfer.sources[:16] == [f"{r}1" for r in "ABCDEFGHIJKLMNOP"]
    assert transfer.targets[-1] == last
