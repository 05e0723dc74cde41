"""A later word that corrects the wash volume ("our washer does 300 µL a cycle, so 300 µL, not
350") changes the washes of the old volume, and only in a sentence about the wash
(plateflow/parse/corrections.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.corrections import corrected_wash_volumes

METHOD = ("1. Add 100 µL of sample to each well and incubate 1 h at RT.\n"
          "2. Wash 4 times with 350 µL wash buffer.\n"
          "3. Add 100 µL of TMB to each well.\n4. Read at 450 nm.\n\n")


def wash_volumes(text: str) -> list[float | None]:
    return [s.volume_ul for s in parse_protocol(text).instrument if s.op == "wash"]


@pytest.mark.parametrize("note", [
    "Update: our washer only takes 300 uL per cycle, so it's 4 x 300 uL, not 350.",
    "Correction - the wash volume is 300 µL, not 350 µL.",
    "Note from Sam: the washer cycle volume should be 300 ul, not 350 (it overflows).",
])
def test_the_wash_takes_the_corrected_volume(note):
    assert wash_volumes(METHOD + note) == [300]


@pytest.mark.parametrize("note", [
    "Add 50 µL, not 100, of the standard.",  # an addition's emphasis: no wash named
    "The wash is 300 µL, not 250.",  # no wash of 250 µL to change
])
def test_other_words_leave_the_wash_alone(note):
    assert wash_volumes(METHOD + note) == [350]


def test_the_pairs_read():
    assert corrected_wash_volumes("so it's 6 x 300 uL per cycle, not 350") == [(350.0, 300.0)]
    assert corrected_wash_volumes("Add 50 µL, not 100.") == []
