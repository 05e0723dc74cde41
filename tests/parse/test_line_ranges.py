"""Rows and columns on the plate the text names (a 384-well text's "columns 3-22" is 16 rows),
and further ranges after the first ("columns 1-2 and 23-24", "rows A-B, G-H")."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.wells import GRIDS, line_wells


@pytest.mark.parametrize("text, size, count, last", [
    ("columns 1-2 and 23-24", 384, 64, "P24"),
    ("columns 1-2 and 11-12", 96, 32, "H12"),
    ("rows A-B and G-H", 96, 48, "H12"),
    ("rows A-B, G-H", 96, 48, "H12"),
    ("columns 3-12", 96, 80, "H12"),
])
def test_every_range_of_a_list_counts(text: str, size: int, count: int, last: str) -> None:
    wells = line_wells(text, GRIDS[size])
    assert len(wells) == count and wells[-1] == last


@pytest.mark.parametrize("title, step, count", [
    ("Kinase assay in a 384-well plate", "Add 5 µL compound to columns 3-22.", 320),
    ("HTRF - 384 well low volume plate", "Dispense 5 µL kinase to rows A-P of columns 1-2.", 32),
    ("Low-volume 384 well assay", "Add 10 µL of detection mix to columns 23 and 24.", 32),
])
def test_a_dispense_takes_the_plate_the_text_names(title: str, step: str, count: int) -> None:
    steps = parse_protocol(f"{title}\n\n1. {step}\n2. Read at 620 nm.\n").instrument
    dispense = next(s for s in steps if isinstance(s, DispenseStep))
    assert isinstance(dispense.target, list) and len(dispense.target) == count
