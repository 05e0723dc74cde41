"""The destination between the verb and its liquid may name its column or row: "Pipette into
the empty wells of column 12 50 µL of X" (the word order of a Dutch or German procedure read
in English) is "Pipette 50 µL of X into the empty wells of column 12"
(word_order.verb_then_destination).  Our own sentences in several wordings."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol


def _first(line: str) -> DispenseStep:
    step = parse_protocol(f"Procedure\n1. {line}\n").instrument[0]
    assert isinstance(step, DispenseStep)
    return step


@pytest.mark.parametrize("line, reagent, volume, wells", [
    ("Pipette into the empty wells of column 12 40 µL of the calibrator.", "calibrator", 40,
     [f"{r}12" for r in "ABCDEFGH"]),
    ("Add to the wells of rows A-B 25 µl of the control serum and incubate 5 min.",
     "control serum", 25, [f"{r}{c}" for r in "AB" for c in range(1, 13)]),
    ("Dispense into all wells of columns 3 to 4 also 80 µL of diluent.", "diluent", 80,
     [f"{r}{c}" for c in (3, 4) for r in "ABCDEFGH"]),
])
def test_the_liquid_after_a_destination_with_its_column(line: str, reagent: str,
                                                       volume: float, wells: list[str]) -> None:
    step = _first(line)
    assert step.reagent == reagent
    assert step.volume_ul == volume
    assert step.target == wells
