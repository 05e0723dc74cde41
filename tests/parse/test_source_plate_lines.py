"""A map of lines from a named source plate ("from the sample plate into the assay plate:
sample column 1 -> assay columns 3 and 5") fills only the destination's lines
(plateflow/parse/source_plate_lines.py): the source plate's column 1 is no well filled."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.source_plate_lines import without_source_lines

RUN = "Robot run\n\n1. Add 50 µL of diluent to wells A1-H12.\n2. {step}\n3. Read at 405 nm.\n"


def columns(wells: list[str]) -> list[int]:
    return sorted({int(w[1:]) for w in wells})


@pytest.mark.parametrize("step, filled", [
    ("Transfer 2 µL of each lysate from the lysate plate into the assay plate: lysate column "
     "1 -> assay columns 7 and 9, lysate column 2 -> assay columns 8 and 10.", [7, 8, 9, 10]),
    ("The robot moves 5 µL of each serum from the serum plate into the test plate: serum "
     "column 3 into test column 11, serum column 4 into test column 12.", [11, 12]),
    ("Pipette 10 µL of each extract from the extract plate to the reading plate: extract "
     "columns 1-2 -> reading columns 5-6.", [5, 6]),
])
def test_only_the_destination_lines_are_filled(step, filled):
    added = parse_protocol(RUN.format(step=step)).instrument[1]
    assert added.op == "dispense" and columns(added.target) == filled


@pytest.mark.parametrize("destination, clause", [
    ("columns 3-6 of the assay plate", "Transfer 2 µL from the sample plate into columns 3-6"),
    ("assay columns 3 and 5", "Add 2 µL of X to assay columns 3 and 5"),  # no source plate
])
def test_a_destination_without_source_lines_stays(destination, clause):
    assert without_source_lines(destination, clause) == destination
