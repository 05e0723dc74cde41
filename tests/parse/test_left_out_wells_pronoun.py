"""Wells that a sentence left out, taken up again by a pronoun, or named bare as a subject.

"Add 30 µL enzyme to every well except A1-A3; these blanks receive 30 µL buffer": the
buffer goes to A1-A3, the wells the enzyme did not go to.  A bare range as the subject
("G11-G12 get 40 µL diluent") is wells too, not the liquid's name.  A pronoun with no
wells left out before it ("they receive ...") makes no step up.
"""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.receiving_wells import wells_as_subject


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize(("sentence", "wells"), [
    ("Add 30 µL enzyme to every well except A1-A3; these blanks receive 30 µL buffer.",
     ["A1", "A2", "A3"]),
    ("Pipette 40 ul lysate into all wells other than column 12; those get 40 ul PBS.",
     [f"{r}12" for r in "ABCDEFGH"]),
    ("Dispense 20 µL cells to all wells excluding B5 and B6 (no-cell wells); they receive "
     "20 µL medium.", ["B5", "B6"]),
])
def test_a_pronoun_after_left_out_wells_is_those_wells(sentence: str, wells: list[str]) -> None:
    steps = _steps(f"Add 10 µL compound to the wells.\n{sentence}\nRead at 450 nm.\n")
    assert [s["op"] for s in steps] == ["dispense", "dispense", "dispense", "read"]
    assert sorted(steps[2]["wells"]) == sorted(wells)
    assert "wells" not in steps[1]  # the first liquid's wells are the layout's, less those


@pytest.mark.parametrize(("piece", "instruction"), [
    ("G11-G12 get 40 µL diluent", "Add 40 µL diluent to G11-G12"),
    ("A1, A2 and A3 receive 25 µl of water", "Add 25 µl of water to A1, A2 and A3"),
    ("H1-H6 are given 15 µL blank buffer", "Add 15 µL blank buffer to H1-H6"),
])
def test_a_bare_range_as_subject_is_the_wells(piece: str, instruction: str) -> None:
    assert wells_as_subject(piece) == instruction


def test_a_pronoun_without_left_out_wells_stays_as_written() -> None:
    text = "Add 25 µL enzyme to all wells; they receive 25 µL buffer."
    assert wells_as_subject(text) == text
