"""Two procedures side by side, divided by a bar: each column is read on its own, left first.

"B.1 60 µl diluent to row A   |  C.1 20 µl lysate per well" reads as two steps of two
columns, not as one line; steps numbered "B.1", "C.2" are list items like "1.", "2.".
"""

from __future__ import annotations

import pytest

from plateflow.parse.lines import _LIST_MARK
from plateflow.parse.ruled_columns import split_ruled_columns
from tests.parse.step_shapes import shapes

_SIDE_BY_SIDE = (
    "Cell lysate assay, two parts\n\n"
    "  PART B (tubes)                    |  PART C (plate)\n"
    "  ----------------------------------+----------------------------------\n"
    "  B.1 thaw the lysates on ice       |  C.1 80 ul buffer into every well\n"
    "  B.2 spin 5 min at 4 C             |  C.2 20 ul lysate per well\n"
    "                                    |  C.3 30 min at 37 C\n"
    "                                    |  C.4 read absorbance 562 nm\n"
    "  ----------------------------------+----------------------------------\n")


def test_each_column_is_read_on_its_own() -> None:
    text = split_ruled_columns(_SIDE_BY_SIDE)
    left = text.index("B.1 thaw")
    right = text.index("C.1 80 ul")
    assert left < text.index("B.2 spin") < right < text.index("C.2 20 ul")
    assert "|" not in text and "----" not in text


def test_the_plate_column_keeps_its_steps() -> None:
    assert shapes(_SIDE_BY_SIDE) == [("dispense", 80.0), ("dispense", 20.0),
                                     ("incubate", 1800.0), ("read", 562.0)]


@pytest.mark.parametrize("text", [
    "Add 50 µL | 100 µL to the wells\nwash | rinse\n",  # a stray bar or two
    "| A | B | C |\n| 1 | 2 | 3 |\n| 4 | 5 | 6 |\n| 7 | 8 | 9 |\n",  # a table keeps its bars
    "step one | x\nstep two | y\nstep three | z\n",  # too few lines
    "|-\n| 1\n| Add standards\n| 40 µL\n| 12 min\n|-\n",  # a wiki table's cell lines
])
def test_no_two_column_run_leaves_the_text(text: str) -> None:
    assert split_ruled_columns(text) == text


@pytest.mark.parametrize("line", ["D.1 100 ul buffer in cols 2-8", "A.12 read at 450 nm",
                                  "C.3. Wash twice"])
def test_a_lettered_step_number_is_a_list_mark(line: str) -> None:
    mark = _LIST_MARK.match(line)
    assert mark is not None and mark.group("mark").rstrip(".") == line.split()[0].rstrip(".")
