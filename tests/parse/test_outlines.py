"""A tab-indented outline (slides, a mind map, an outline view) pasted as the protocol: its
items are read one by one under their titles (issue 13, line structure)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, ShakeStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.outlines import outline_as_list

_OUTLINES = [
    ("MTT viability - group meeting\n\tK. Ito, week 50\nBefore the plate\n"
     "\tMTT stock 5 mg/mL in PBS\n\t\tFilter, keep dark\nOn the plate\n"
     "\t10 ul MTT stock per well\n\tIncubate 3 h at 37 C\n\t100 ul solubilisation solution\n"
     "\t\tPipette up and down\n\tRead A570\nPitfalls\n\tPhenol red in the medium\n",
     [DispenseStep, IncubateStep, DispenseStep, ReadStep]),
    ("BCA in 96 wells\nMaking the WR\n\t50 parts A + 1 part B\n\t\tGreen, not turbid\n"
     "Plate\n\tClear flat-bottom 96-well plate (any brand)\n"
     "\t25 ul standard or sample per well\n\t\tDuplicates\n\t200 ul working reagent\n"
     "\tShake 30 s\n\tIncubate 30 min 37 C\n\tRead at 562 nm\n",
     [DispenseStep, DispenseStep, ShakeStep, IncubateStep, ReadStep]),
    ("Sandwich ELISA outline\nCoating\n\t100 ul capture antibody per well\n"
     "\tOvernight 4 C\nBlocking\n\tWash 3x 300 ul PBST\n\t200 ul blocking buffer\n\t1 h RT\n"
     "Detection\n\tHalf-area plate, keep it covered\n\t100 ul TMB\n\t15 min RT dark\n"
     "\tRead 450 nm\n",
     [DispenseStep, IncubateStep, WashStep, DispenseStep, IncubateStep, DispenseStep,
      IncubateStep, ReadStep]),
]


@pytest.mark.parametrize(("text", "kinds"), _OUTLINES)
def test_an_outline_is_read_item_by_item(text, kinds):
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == kinds
    volumes = [s.volume_ul for s in steps if isinstance(s, DispenseStep)]
    assert all(volumes)  # each volume stays with its own item's liquid


def test_an_outline_keeps_its_bench_section_off_the_plate():
    steps = parse_protocol(_OUTLINES[0][0]).instrument
    assert not any("stock 5 mg" in (getattr(s, "reagent", "") or "") for s in steps)
    assert steps[0].volume_ul == 10


@pytest.mark.parametrize("text", [
    # paragraphs with a tab before their first line: prose, not an outline
    "Assay\n\tAdd 100 ul of the substrate to every well of the plate and leave it for thirty\n"
    "minutes at room temperature in the dark before the stop solution goes in.\n"
    "\tThen add 50 ul of the stop solution to every well and read the plate at 450 nm\n"
    "within a quarter of an hour, with the reference filter set to 630 nm as usual.\n",
    # a table whose cells are separated by tabs, not an outline
    "Step\tReagent\tVolume\n1\tSample\t50 ul\n2\tConjugate\t50 ul\n",
    # an outline of one title only
    "Plate\n\t50 ul sample\n\t50 ul conjugate\n\t1 h RT\n\tRead 450\n",
])
def test_text_that_is_no_outline_is_unchanged(text):
    assert outline_as_list(text) == text
