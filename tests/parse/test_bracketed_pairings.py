"""An operator inside a remark pairs things; it computes only where the bracket is an operand.

"5 ul serum, one column = 8 samples, duplicates in columns (3+4, 5+6 ...)" names the layout:
the "+" joins two columns and the "=" says what a column holds, so the line is a step, not
a worked calculation; "(2 mg/mL * 10 mL) / 800 mg/mL = 0.025 mL" still computes.
"""

from __future__ import annotations

import pytest

from plateflow.parse.calculations import is_calculation
from tests.parse.step_shapes import shapes


@pytest.mark.parametrize(("line", "volume"), [
    ("Columns 3-10: 10 ul serum, one column = 8 donors, in duplicate (3+4, 5+6 ...)", 10.0),
    ("Rows A-H: 20 ul lysate per well, one row = one treatment, columns in pairs (1+2, 3+4)",
     20.0),
    ("Column 11 and 12: 25 ul plasma, 1 column = 8 mice, paired columns (11+12, duplicates)", 25.0),
])
def test_a_pairing_in_brackets_is_no_calculation(line: str, volume: float) -> None:
    assert not is_calculation(line)
    assert shapes(f"Plate map\n\n{line}\nRead at 450 nm.\n") == [("dispense", volume),
                                                                 ("read", 450.0)]


@pytest.mark.parametrize("line", [
    "(2 mg/mL * 10 mL) / 800 mg/mL = 0.025 mL of the oil stock",
    "(25 + 475) µL = 500 µL of standard 1",
    "Needed: (8 x 12) + 4 = 100 wells of conjugate",
])
def test_a_bracket_that_is_an_operand_still_computes(line: str) -> None:
    assert is_calculation(line)
