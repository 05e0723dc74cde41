"""Wells left out of "all wells" in more ways: "(not to NSB!)", "skipping the NSB wells",
"but not into the blank wells", "not to the blank wells" (words in lexicon/groups.yaml).
Sentences written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.model.selection import WellSelection
from plateflow.parse import parse_protocol

FIRST = "Procedure\n1. Add 25 uL of standard or sample per well.\n2. "


@pytest.mark.parametrize("sentence, left_out", [
    ("Add 50 uL rabbit anti-cortisol Ab to all (not to NSB!).", "nsb"),
    ("Add 50 uL rabbit antiserum to all wells (not to NSB!).", "nsb"),
    ("Add 50 uL of antiserum to every well, skipping the NSB wells.", "nsb"),
    ("Pipette 50 uL of tracer into all wells but not into the blank wells.", "blanks"),
    ("Add 50 uL of conjugate to all wells, not to the blank wells.", "blanks"),
    ("Add 50 uL of conjugate to each well, omitting the blank wells.", "blanks"),
])
def test_all_wells_less_a_group(sentence: str, left_out: str) -> None:
    step = parse_protocol(FIRST + sentence + "\n").instrument[1]
    assert isinstance(step, DispenseStep)
    assert isinstance(step.target, WellSelection), step.target
    assert [name.lower() for name in step.target.exclude] == [left_out]


def test_all_wells_with_nothing_left_out_stays_all() -> None:
    step = parse_protocol(FIRST + "Add 100 uL of conjugate to all wells.\n").instrument[1]
    assert step.target == "all"
