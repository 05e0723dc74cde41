"""A plate fill written as pieces apart by ";" - "B2-G11 = 180 µL LB; then 20 µL culture into
B2-G10; 20 µL LB into B11-G11" - is one addition a piece (plateflow/parse/clauses.py: a piece
that labels its own wells with "=" or ":", and "; then"), not the first volume of one clause.
Our own texts."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

TEXTS = [
    ("Fill\n\nA1-H6 = 100 µL buffer; A7-H12 = 50 µL buffer.\n", [100, 50]),
    ("Fill\n\nC1-C12 = 90 uL diluent; then 10 uL serum into C1-C12; 10 uL water into D1-D12.\n",
     [90, 10, 10]),
    ("Setup\n\nwells A1-A6: 30 µL standard; then 70 µL reagent into A1-A6.\n", [30, 70]),
]


@pytest.mark.parametrize(("text", "volumes"), TEXTS)
def test_each_piece_is_an_addition(text: str, volumes: list[float]) -> None:
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert [d.volume_ul for d in dispenses] == volumes
