"""A text that names no plate format but works in a column past 12 ("columns 13-24",
"column 23") works in a 384-well plate: its columns have 16 rows (A-P), not 8."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.wells import GRIDS, plate_grid


@pytest.mark.parametrize("text, first", [
    ("- Dispense 20 uL of medium into columns 1-2.\n"
     "- Dispense 20 uL of cell suspension into columns 3-24.\n- Read fluorescence.\n",
     ["A1", "B1", "C1", "D1", "E1", "F1", "G1", "H1", "I1", "J1", "K1", "L1", "M1", "N1",
      "O1", "P1"]),
    ("1. Add 5 uL of buffer to column 1.\n2. Add 5 uL of inhibitor to columns 13 and 14.\n"
     "3. Read luminescence.\n", None),
    ("Plate: PL-384 black.\n- Add 10 uL of vehicle to cols 23-24.\n"
     "- Add 10 uL of drug to col 1.\n- Read absorbance at 570 nm.\n", None),
])
def test_a_column_past_twelve_makes_a_384_well_plate(text, first):
    assert plate_grid(text) == GRIDS[384]
    steps = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert all(len(s.target) % 16 == 0 for s in steps)
    if first:
        assert steps[0].target == first + [w.replace("1", "2") for w in first]


@pytest.mark.parametrize("text", [
    "Add 50 uL to columns 1-12 of the plate.",
    "Use an HPLC column 25 cm long.",
    "Add 100 uL to column 12, then read.",
])
def test_other_columns_keep_the_96_well_plate(text):
    assert plate_grid(text) == GRIDS[96]


def test_a_named_format_still_wins():
    assert plate_grid("In a 1536-well plate, add 2 uL to columns 13-24.") == GRIDS[1536]
