"""A PDF's page numbers and table of contents are no steps and no part of one.

"Page 2 of 3" between two lines of a step, "- 4 -" at a page's foot and the contents'
"Washing ....... 3" stood in the text as it was pasted; the contents' entries read as steps
(a wash before the procedure), a footer cut the step it fell into.
"""

from __future__ import annotations

import pytest

from plateflow.parse.page_furniture import blank_page_furniture
from tests.parse.step_shapes import shapes

_PROCEDURE = ("1  Coating\n"
              "Add 100 µL capture antibody to each well and incubate overnight at 4 °C.\n"
              "2  Washing\n"
              "Wash the plate 3 times with 300 µL wash buffer.\n"
              "3  Detection\n"
              "Add 100 µL TMB, wait 15 min, add 50 µL stop solution and read at 450 nm.\n")
_SHAPES = [("dispense", 100.0), ("incubate", 28800.0), ("wash",), ("dispense", 100.0),
           ("incubate", 900.0), ("dispense", 50.0), ("read", 450.0)]


@pytest.mark.parametrize("contents", [
    "Contents\n1  Coating ........................ 2\n2  Washing ..................... 3\n"
    "3  Detection .................. 3\n",
    "Table of contents:\nCoating . . . . . . . . 2\nWashing . . . . . . . . 3\n"
    "Reading the plate . . . . 4\n",
    "Inhaltsverzeichnis\n1 Beschichtung ______________ 2\n2 Waschen ______________ 3\n",
])
def test_a_table_of_contents_makes_no_steps(contents: str) -> None:
    text = f"Sandwich ELISA, manual v2\n\n{contents}\n{_PROCEDURE}"
    assert shapes(text) == _SHAPES


@pytest.mark.parametrize("footer", ["Page 2 of 3", "- 2 -", "Seite 2 von 3", "page 2/3"])
def test_a_page_footer_inside_a_step_leaves_it_whole(footer: str) -> None:
    text = ("Sandwich ELISA, manual v2\n\n"
            "1. Add 100 µL capture antibody to each well and incubate the plate\n"
            f"                                   {footer}\n"
            "overnight at 4 °C.\n"
            "2. Wash the plate 3 times with 300 µL wash buffer.\n")
    blanked = blank_page_furniture(text)
    assert len(blanked) == len(text) and footer not in blanked
    assert shapes(text) == [("dispense", 100.0), ("incubate", 28800.0), ("wash",)]


@pytest.mark.parametrize("line", [
    "Step 2 of 3: add 50 µL substrate",
    "Dilute 1:2 ... 1:64 in buffer",
    "Page the operator when the run ends.",
])
def test_a_step_that_looks_like_furniture_stays(line: str) -> None:
    text = f"Assay\n\n{line}\nRead at 450 nm.\n"
    assert blank_page_furniture(text) == text
