"""Rows crossed with columns by "x" or "×", also when the rows are bare letters.

"A-D x cols 1-6" is the 24 wells where rows A-D meet columns 1-6 (it was read as whole
columns 1-6, 48 wells, and the run verified); "rows B–D × columns 2–3" is six wells (a
"×" between the two lines was not taken for a cross). A lone letter range with no column
beside it ("Plate A-D") names no wells.
"""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse.parser import parse_protocol
from plateflow.parse.wells import line_wells


def _wells(rows: str, columns: range) -> list[str]:
    return [f"{r}{c}" for r in rows for c in columns]


def _target(sentence: str) -> object:
    protocol = parse_protocol(f"Test assay\n\n1. {sentence}\n2. Read the plate at 450 nm.\n")
    step = next(s for s in protocol.instrument if isinstance(s, DispenseStep))
    return step.target


@pytest.mark.parametrize(("sentence", "rows", "columns"), [
    ("Dispense 10 µL substrate to A-D x cols 1-6.", "ABCD", range(1, 7)),
    ("Add 25 uL of buffer into E–H × columns 7–12.", "EFGH", range(7, 13)),
    ("Pipette 50 µl diluent to columns 2-3 x B-D.", "BCD", range(2, 4)),
    ("Add 40 µL inhibitor to rows B–D × columns 2–3.", "BCD", range(2, 4)),
])
def test_rows_crossed_with_columns_are_the_wells_where_they_meet(sentence, rows, columns):
    assert sorted(_target(sentence)) == sorted(_wells(rows, columns))


@pytest.mark.parametrize("text", ["Plate A-D x 3 replicates", "strips A-D", "kit lots A-C"])
def test_a_letter_range_with_no_column_beside_it_names_no_wells(text: str):
    assert line_wells(text) == []
