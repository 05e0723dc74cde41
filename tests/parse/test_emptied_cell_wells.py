"""The first step empties the cells' medium from named wells ("Aspirate the medium carefully
from columns 1 to 10", "Remove the culture medium gently from the wells with cells (columns
1-10)"): plate work, and the wells it names are the ones "these wells" of the next step mean.
An adverb between the medium and "from", columns or rows named without the word "wells", and a
bracket after "the wells" that names them are read (read_patterns._MEDIUM_FROM_CELLS,
read_liquid_out, read_emit._WELLS_NAMED).  Our own sentences in several wordings."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

COLUMNS_1_TO_4 = [f"{r}{c}" for c in range(1, 5) for r in "ABCDEFGH"]
ROWS_A_B = [f"{r}{c}" for r in "AB" for c in range(1, 13)]


@pytest.mark.parametrize("first, wells", [
    ("Aspirate the medium carefully from columns 1 to 4.", COLUMNS_1_TO_4),
    ("Remove the culture medium gently from the wells with cells (columns 1-4).",
     COLUMNS_1_TO_4),
    ("Discard the spent media slowly from rows A and B.", ROWS_A_B),
    ("Aspirate the old medium from the treated wells (rows A-B).", ROWS_A_B),
])
def test_the_next_step_takes_the_emptied_wells(first: str, wells: list[str]) -> None:
    text = f"Procedure\n1) {first}\n2) Add 120 µl PBS to these wells.\n"
    steps = parse_protocol(text).instrument
    assert [s.op for s in steps] == ["remove", "dispense"]
    assert steps[0].target == wells
    assert steps[1].target == wells


def test_a_wash_of_these_wells_after_the_emptying() -> None:
    text = ("Procedure\n1) Aspirate the medium gently from the wells with cells (columns 1-4)."
            "\n2) Wash these wells twice with 150 µl PBS per well.\n")
    steps = parse_protocol(text).instrument
    assert [s.op for s in steps] == ["wash"]  # (the wash empties the wells first)
    assert steps[0].target == COLUMNS_1_TO_4


def test_medium_from_tubes_stays_bench_work() -> None:
    text = ("Procedure\n1) Aspirate the medium carefully from the tubes.\n"
            "2) Add 120 µl PBS to all wells.\n")
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["dispense"]
