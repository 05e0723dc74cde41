"""Plate lines joined by "+" ("columns 1+12 = 200 µL water") name two lines; the sentence is a
fill, not a worked calculation (plateflow/parse/calculations.py).  Our own sentences."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.calculations import is_calculation

FILLS = [
    "columns 1+12 = 200 uL water (no samples)",
    "rows A + H = 150 µL PBS, the evaporation barrier",
    "Border: rows A+H and cols 1+12 = 250 µL medium",
]


@pytest.mark.parametrize("text", FILLS)
def test_joined_lines_are_no_sum(text: str) -> None:
    assert not is_calculation(text)
    steps = parse_protocol(f"Plate fill\n\n{text}.\n").instrument
    assert len(steps) == 1 and isinstance(steps[0], DispenseStep)


def test_sums_are_still_calculations() -> None:
    assert is_calculation("volume = 25 uL + 475 uL = 500 uL")
    assert is_calculation("wells needed: 2 x 8 + 4 = 20")
