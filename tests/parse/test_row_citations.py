"""A step that cites a labelled row of a pipetting table takes that row's volume; the rows
are no steps of their own (issue 13, tables of per-well volumes); a cell count is no name."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.reagents import clean_phrase

_TEXTS = [
    ("Step 1. Add assay medium to each well (Table 1, line A).\n"
     "Step 2. Add the substrate (Table 1, line B).\nStep 3. Incubate 20 min at 37 C.\n"
     "Step 4. Wash twice with wash buffer (Table 1, line C, per wash).\n"
     "Step 5. Read at 405 nm.\n\nTable 1. Volumes per well\n"
     "  Line A - Assay medium .............. 90 ul\n"
     "  Line B - Substrate ................. 10 ul (blank wells: medium\n"
     "                                       instead)\n"
     "  Line C - Wash buffer ............... 250 ul\n"),
    ("1) Pipette buffer into every well, see row 1 of the scheme.\n"
     "2) Pipette substrate into every well, see row 2 of the scheme.\n"
     "3) Leave 20 min at 37 C.\n4) Wash twice with wash buffer, see row 3.\n"
     "5) Read the plate at 405 nm.\n\nPipetting scheme\nRow 1: buffer 90 µL\n"
     "Row 2: substrate 10 µL\nRow 3: wash buffer 250 µL\n"),
    ("- add the medium to each well (volume: item A below)\n"
     "- add the substrate to each well (volume: item B)\n"
     "- incubate 20 min, 37 C\n- wash 2x with wash buffer (item C)\n- read 405 nm\n\n"
     "Volumes\nItem A) medium, 90 ul per well\nItem B) substrate, 10 ul per well\n"
     "Item C) wash buffer, 250 ul per well and wash\n"),
]


@pytest.mark.parametrize("text", _TEXTS)
def test_a_step_takes_the_volume_of_the_row_it_cites(text):
    steps = parse_protocol("Phosphatase assay\n\n" + text).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, WashStep,
                                        ReadStep]
    assert [steps[0].volume_ul, steps[1].volume_ul, steps[3].volume_ul] == [90, 10, 250]


def test_one_line_of_prose_cites_no_table():
    text = ("Assay\n\nAdd 100 ul of sample to row A.\nAdd the substrate to each well (see "
            "line B).\nRead at 405 nm.\n\nLine B - substrate 10 ul\n")
    steps = parse_protocol(text).instrument
    assert steps[1].volume_ul is None  # a single citation changes nothing


@pytest.mark.parametrize(("phrase", "name"), [
    ("5 x 10^4 cells", "cells"), ("50,000 HeLa cells", "HeLa cells"), ("2e4 cells", "cells"),
    ("20 000 cells per well", "cells"), ("100 ul of cell suspension", "cell suspension"),
])
def test_a_cell_count_is_no_part_of_the_liquid_s_name(phrase, name):
    assert clean_phrase(phrase) == name
