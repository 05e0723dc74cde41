"""The start of the plate a transfer well to well comes from is not the run plate's (F14).

"Plate seeded yesterday, cells in all 96 wells", then "transfer 50 µL of supernatant from
each well of the cell plate to the same well of a new assay plate": the seeded plate is the
cell plate, and the assay plate the run works in starts empty.  The parser listed the cell
plate's cells and medium as the assay plate's start, so the compiler preloaded 100 µL of
medium on cells into every assay well.  A start that has cells when the move's source is a
plate of cells, or that names the source plate, is now left out with one warning naming
its line; the assay plate's own start (a coating, its own buffer) stays.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.loop import translate
from plateflow.model.layout_io import read_layout
from plateflow.parse import parse_protocol

_HEAD = "LDH release assay\n\n"
_TAIL = ("Add 50 uL of reaction mix to each well of the assay plate.\n"
         "Incubate 30 min at room temperature.\n"
         "Read absorbance at 490 nm.\n")
_CELL_MOVE = ("Transfer 50 uL of supernatant from each well of the cell plate to the same "
              "well of a new assay plate.\n")

# (the start sentence, the move sentence, the source plate): the seeded plate said without
# naming it, in different wordings, and moves from a plate of cells worded differently
_CELL_STARTS = [
    ("Plate seeded yesterday, cells in all 96 wells, 100 uL medium per well.\n", _CELL_MOVE,
     "cell plate"),
    ("Cell plate: 96w TC plate seeded yesterday, cells in all 96 wells (100 uL medium).\n",
     _CELL_MOVE, "cell plate"),
    ("The previous day, HeLa cells had been plated in 150 uL of complete medium per well.\n",
     "Move 50 uL of medium from every well of the cell plate into the corresponding well of "
     "the assay plate.\n", "cell plate"),
    ("The plate already contains cells in 90 uL of culture medium per well.\n",
     "Pipette 50 uL of culture supernatant out of every well of the cell plate into the "
     "matching well of a fresh flat-bottom plate (assay plate).\n", "cell plate"),
    ("Cells were seeded at 10,000/well the day before in 100 uL medium.\n",
     "Transfer 50 uL of supernatant from the culture plate to the same wells of the assay "
     "plate.\n", "culture plate"),
]


@pytest.mark.parametrize("start, move, source", _CELL_STARTS)
def test_the_cell_plates_start_is_not_the_assay_plates(start, move, source):
    protocol = parse_protocol(_HEAD + start + move + _TAIL)
    assert protocol.instrument[0].per_well_from == source
    assert protocol.plate_start == []
    said = [w for w in protocol.warnings if "plate start" in w]
    assert len(said) == 1
    assert said[0].startswith("line 3: ") and f"is the {source}'s" in said[0]
    assert "starts empty" in said[0]


def test_a_start_that_names_the_source_plate_is_that_plates():
    # the dilution plate is washed and read too, so the plate plan keeps its sentences as
    # plate work: the start that names it is still not the assay plate's
    text = (_HEAD + "The wells of the dilution plate already hold 100 uL of diluent.\n"
            "Move 50 uL of each dilution from the dilution plate into the corresponding wells "
            "of the assay plate.\n" + _TAIL + "Wash the dilution plate once.\n"
            "Read the dilution plate at 450 nm.\n")
    protocol = parse_protocol(text)
    assert protocol.plate_start == []
    assert any("is the dilution plate's" in w for w in protocol.warnings)


@pytest.mark.parametrize("start, move, on", [
    # the assay plate's own coating, under a move from a cell plate
    ("The assay plate is pre-coated with capture antibody.\n", _CELL_MOVE, "capture antibody"),
    # cells seeded in the run plate; the move comes from a plate that holds no cells
    ("Cells were seeded at 10,000/well the day before in 100 uL medium.\n",
     "Move 50 uL of each dilution from the dilution plate into the corresponding wells of the "
     "assay plate.\n", "cells"),
    # no move well to well: the seeded plate is the run plate
    ("Cells were seeded at 10,000/well the day before in 100 uL medium.\n",
     "Add 50 uL of lysis buffer to each well.\n", "cells"),
])
def test_the_run_plates_own_start_stays(start, move, on):
    protocol = parse_protocol(_HEAD + start + move + _TAIL)
    assert [s.on for s in protocol.plate_start] == [on]
    assert not any("plate start" in w for w in protocol.warnings)


def test_the_assay_wells_start_empty_in_the_run(tmp_path: Path):
    layout = tmp_path / "layout.csv"
    layout.write_text("well,role,level,concentration,sample,replicate\n" + "".join(
        f"{r}2,sample,,,S{r},1\n" for r in "BCD"), encoding="utf-8")
    record = translate(_HEAD + _CELL_STARTS[0][0] + _CELL_MOVE + _TAIL, read_layout(layout))
    attempt = record.attempts[-1]
    assert attempt.sequence.preloaded == {}
    # the move and the reaction mix, and no medium from the cell plate under them
    assert attempt.simulation.wells["B2"].final_volume_ul == pytest.approx(100.0)
