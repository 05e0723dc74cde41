"""Two kinds of handout text that hold no plate step: a "fill" of a paper form or a map
(plateflow/parse/paper_forms.py, lexicon/paper_forms.yaml), and a heading with a dashed
remark after its words ("Troubleshooting - what can go wrong"), whose section is read by
its heading word like any other (plateflow/parse/lines.py, ``_TRAILING_REMARK``)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

PLATE = ("1. Add 50 µL of sample to each well.\n{line}\n"
         "2. Add 100 µL of substrate to each well.\n3. Read at 405 nm.\n")


@pytest.mark.parametrize("line", [
    "Fill in the plate map in your notebook before you start!",
    "Fill out the sample sheet for the core facility.",
    "Fill in your worksheet as you go.",
    "Please fill in the plate layout template first.",
])
def test_filling_in_a_form_is_no_dispense(line):
    found = parse_protocol(PLATE.format(line=line))
    assert [s.op for s in found.instrument] == ["dispense", "dispense", "read"]


@pytest.mark.parametrize("line, wells", [
    ("Fill the empty wells with 200 µL of water.", None),
    ("Fill the outer wells of the map with 200 µL of PBS.", None),
])
def test_filling_wells_is_still_a_dispense(line, wells):
    found = parse_protocol(PLATE.format(line=line))
    assert [s.op for s in found.instrument] == ["dispense", "dispense", "dispense", "read"]
    assert found.instrument[1].volume_ul == 200


@pytest.mark.parametrize("heading", [
    "Troubleshooting - the usual mistakes",
    "Data analysis – after the practical",
    "Troubleshooting — what goes wrong most often",
])
def test_a_heading_with_a_dashed_remark_keeps_its_kind(heading):
    text = ("Procedure\n1. Add 50 µL of sample to each well.\n2. Read at 405 nm.\n\n"
            f"{heading}\n* Bubbles? Pop them with a tip before reading.\n"
            "* Report: absorbance A405 against concentration, with R2.\n")
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "read"]


def test_a_dashed_step_line_stays_a_step():
    text = "Add 50 µL of sample to each well.\nIncubate - 30 min at 37 °C\nRead at 405 nm.\n"
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "incubate", "read"]
