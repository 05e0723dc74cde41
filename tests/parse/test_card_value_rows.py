"""A bench card's value column: a line set under the value of "Label:   value" is a row.

"Then:   200 µL reagent to each column" / "        tap to mix for 10 s" / "        10 min at
37 °C" are three steps; read as one wrapped paragraph they made one.  A line that goes on
from the one above (after a comma, a bracket or a word such as "with") still joins it.
"""

from __future__ import annotations

from plateflow.parse.card_rows import is_card_row
from tests.parse.step_shapes import shapes


def test_rows_under_a_label_are_steps_of_their_own() -> None:
    text = ("Glucose oxidase card\n\n"
            "Wells:     10 ul sample or standard per well\n"
            "After:     150 ul GOD-PAP reagent to every well\n"
            "           shake the plate gently for 20 s\n"
            "           15 min at 37 C (lid on)\n"
            "           read at 505 nm\n")
    assert shapes(text) == [("dispense", 10.0), ("dispense", 150.0), ("shake",),
                            ("incubate", 900.0), ("read", 505.0)]


def test_rows_under_a_long_label_line() -> None:
    text = ("Bradford card\n\n"
            "Samples:   5 ul of each lysate or BSA standard into the wells\n"
            "Dye:       250 ul Coomassie reagent into every well with the repeater\n"
            "           mix on the shaker for 30 s\n"
            "           leave 10 min at room temperature\n"
            "           read the absorbance at 595 nm\n")
    assert shapes(text) == [("dispense", 5.0), ("dispense", 250.0), ("shake",),
                            ("incubate", 600.0), ("read", 595.0)]


def test_a_wrapped_value_still_joins_its_label_line() -> None:
    text = "Step 2:   add 100 ul of the diluted\n          conjugate to each well\n"
    assert not is_card_row(text, 0, "Step 2:   add 100 ul of the diluted",
                           "          conjugate to each well")
    text = "Then:   add 50 ul buffer (pre-warmed,\n        mix gently first)\n"
    assert not is_card_row(text, 0, "Then:   add 50 ul buffer (pre-warmed,",
                           "        mix gently first)")


def test_a_row_must_start_in_the_value_column() -> None:
    text = "Then:     add 50 ul buffer\n   incubate 10 min\n"
    assert not is_card_row(text, 0, "Then:     add 50 ul buffer", "   incubate 10 min")
    text = "Then:     add 50 ul buffer\n          incubate 10 min\n"
    assert is_card_row(text, 0, "Then:     add 50 ul buffer", "          incubate 10 min")
