"""Two rows or two columns joined by "+" ("rows A+H", "columns 1 + 12", "cols 3+4") are those
two lines, not a range and not one line (plateflow/parse/wells.py).  Our own phrases."""

from __future__ import annotations

import pytest

from plateflow.parse.wells import line_wells

CASES = [
    ("border: rows A+H and columns 1+12 get 200 µL water", 36),
    ("blanks in columns 3 + 4", 16),
    ("rows B+C only, the rest empty", 24),
]


@pytest.mark.parametrize(("text", "count"), CASES)
def test_plus_joins_two_lines(text: str, count: int) -> None:
    wells = line_wells(text)
    assert len(wells) == count
    assert len(set(wells)) == count


def test_the_two_lines_and_nothing_between() -> None:
    wells = set(line_wells("columns 1+12"))
    assert wells == {f"{r}{c}" for r in "ABCDEFGH" for c in (1, 12)}
    assert not set(line_wells("rows A+H")) & {"B1", "D5", "G12"}
