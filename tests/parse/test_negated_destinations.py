"""A destination said with "not" leaves those wells out; it never becomes the destination.

"Add 100 µL CellTiter-Glo per well (B2-G11), NOT to the PBS outer wells" once sent the
reagent to exactly the outer wells (the phrase after "to" was read as the destination).
"not to", "but not", "not into" and a bare "not" before wells are leaving-out words
(``except`` in ``lexicon/groups.yaml``), as "except" and "excluding" are.
"""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.model.selection import WellSelection
from plateflow.parse import parse_protocol

_EDGE = {f"{r}{c}" for r in "ABCDEFGH" for c in range(1, 13)
         if r in "AH" or c in (1, 12)}
_INNER = {f"{r}{c}" for r in "BCDEFG" for c in range(2, 12)}


def _step(sentence: str) -> DispenseStep:
    step = parse_protocol(f"1. {sentence}\n2. Read at 450 nm.\n").instrument[0]
    assert isinstance(step, DispenseStep)
    return step


@pytest.mark.parametrize("sentence", [
    "Add 100 uL CellTiter-Glo per well (B2-G11), NOT to the PBS outer wells.",
    "Add 100 µL of TMB to wells B2-G11 (not to the outer wells).",
    "Pipette 100 µl detection reagent into B2-G11 but not into the edge wells.",
])
def test_wells_and_a_negated_phrase_keep_the_wells_less_the_phrase(sentence):
    assert set(_step(sentence).target) == _INNER


@pytest.mark.parametrize("sentence", [
    "Add 100 µL of reagent to each well but not to the outer wells.",
    "Add 50 µL of substrate to all wells, not the edge wells.",
    "Dispense 100 uL of lysis buffer to every well, not into the perimeter wells.",
])
def test_every_well_but_not_some_is_a_selection_without_them(sentence):
    target = _step(sentence).target
    assert isinstance(target, WellSelection) and not target.include
    assert set(target.exclude) == _EDGE


@pytest.mark.parametrize("sentence, expected", [
    ("Pipette 50 µl substrate into columns 1-11, not into column 12.",
     {f"{r}{c}" for r in "ABCDEFGH" for c in range(1, 12)}),
    ("Add 50 µL of buffer to wells A1-A6, but not to A3.", {"A1", "A2", "A4", "A5", "A6"}),
])
def test_named_wells_less_a_negated_line(sentence, expected):
    assert set(_step(sentence).target) == expected


def test_a_not_that_leaves_no_wells_out_changes_nothing():
    assert _step("Add 100 µL of TMB to each well, not to exceed 200 µL.").target == "all"
