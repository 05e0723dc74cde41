"""A line of a materials or reagents list that says how the user makes a liquid is bench work,
listed as a MANUAL item in its words (it was dropped without a line); a plain list of what the
run needs stays out (parse/materials_preparations.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

TEXT = ("BCA assay\n\nReagents\n- {line}\n- 96-well clear flat-bottom plate\n\nProcedure\n"
        "1. Add 200 µL working reagent to each well.\n2. Read absorbance at 562 nm.\n")


@pytest.mark.parametrize("line", [
    "Working reagent (WR): 50 parts BCA reagent A + 1 part reagent B, made fresh, 20 mL.",
    "BSA standards 0-2000 ug/mL (8 points) made in lysis buffer.",
    "Dilute the conjugate 1:100 in assay buffer just before use.",
    "Detection antibody, reconstituted with 1 mL water.",
])
def test_a_preparation_in_a_reagents_list_is_manual_work(line):
    manual = [m.text for m in parse_protocol(TEXT.format(line=line)).manual]
    assert line in manual
    assert "96-well clear flat-bottom plate" not in manual


def test_a_plain_list_of_reagents_adds_no_manual_item():
    manual = parse_protocol(TEXT.format(line="BCA reagent A and reagent B (kit)")).manual
    assert [m.text for m in manual] == []
