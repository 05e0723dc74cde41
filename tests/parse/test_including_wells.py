"""An addition to every well "including the blanks in row H" goes to every well: the wells
after "including" are a part of the destination, not the destination
(plateflow/parse/wells.py ``without_order``)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench

START = "1. Add 50 µL of sample to the sample wells.\n2. "


def second(text: str) -> dict:
    return to_bench(parse_protocol(START + text + "\n3. Read at 340 nm.\n"))["instrument"][1]


@pytest.mark.parametrize("text", [
    "Put 150 µL of reaction mix into every well, including the blanks in row H.",
    "Add 100 µL of substrate to all wells, including the controls in column 12.",
    "Pipette 50 µL of TMB into each well (including the blank wells in row A).",
])
def test_every_well_stays_every_well(text):
    step = second(text)
    assert step["op"] == "dispense" and "wells" not in step


def test_named_lines_before_including_are_kept():
    step = second("Add 100 µL of buffer to columns 1-2, including the blanks in column 1.")
    assert len(step["wells"]) == 16
