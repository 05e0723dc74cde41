"""The numbers of a line noun after a comma or in brackets: "each column, 1 to 12".

"to each column, 1 to 12", "every row (A-H)", "each column (3-6)" name those lines as
"columns 1 to 12" does; a number after the comma that is no range ("each column, 3 times")
names none.
"""

from __future__ import annotations

import pytest

from plateflow.parse.wells import line_wells


@pytest.mark.parametrize(("phrase", "count", "first", "last"), [
    ("to each column, 1 to 12", 96, "A1", "H12"),
    ("into every row (B-D)", 36, "B1", "D12"),
    ("to each column (3 through 6), one pass per column", 32, "A3", "H6"),
    ("down each row, A to H", 96, "A1", "H12"),
])
def test_a_range_in_apposition_names_its_lines(phrase: str, count: int, first: str,
                                               last: str) -> None:
    wells = line_wells(phrase)
    assert len(wells) == count
    assert first in wells and last in wells


@pytest.mark.parametrize("phrase", [
    "to each column, 3 times",
    "into every row (2 passes)",
    "to each column, 12 channels at once",
])
def test_a_count_after_the_comma_names_no_lines(phrase: str) -> None:
    assert line_wells(phrase) == []
