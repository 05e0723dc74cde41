"""A procedure-table row that counts washes ("Wash Buffer, 4 washes | 300 µL") is a wash of
that liquid, not an addition of it followed by a wash."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.parse import parse_protocol

TABLE = """\
| Step | Reagent | Volume | Time |
|------|---------|--------|------|
| 1 | Samples | 100 µL | 1 h |
| 2 | {wash} | 300 µL | - |
| 3 | Conjugate | 100 µL | 30 min |
"""


@pytest.mark.parametrize("cell, liquid, repeats", [
    ("Wash Buffer, 4 washes", "Wash Buffer", 4),
    ("PBS-T, wash x 3", "PBS-T", 3),
    ("5x washes with wash buffer", "wash buffer", 5),
])
def test_a_counted_wash_row_is_one_wash(cell: str, liquid: str, repeats: int) -> None:
    steps = parse_protocol(TABLE.format(wash=cell)).instrument
    washes = [s for s in steps if isinstance(s, WashStep)]
    assert len(washes) == 1
    assert (washes[0].reagent, washes[0].repeats, washes[0].volume_ul) == (liquid, repeats, 300.0)
    assert not any(isinstance(s, DispenseStep) and "wash" in s.reagent.lower() for s in steps)
