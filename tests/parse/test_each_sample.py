"""A liquid said one per well or row - "each serum", "every 1:100 plasma", "into its own
well", "to column 1 of its row" - is the layout's samples, not one trough; an assay reagent or
a serum used as a blocker stays a reservoir liquid."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

_START = "Titration ELISA\n\nAdd 100 µL of coating antigen to each well.\n"


def _second(text: str):
    return parse_protocol(_START + text).instrument[1]


@pytest.mark.parametrize("sentence", [
    "Add 200 uL of each 1:100 serum to column 1 of its row.",
    "Add 200 µL of each serum (1:100) into the wells of column 1.",
    "Pipette 100 µL of every diluted plasma into the wells.",
    "Put 50 ul of the lysate in column 1 of its row.",
    "Pipette 100 µL of each sample into its own well.",
])
def test_a_liquid_said_one_per_well_or_row_comes_from_the_layout(sentence):
    assert _second(sentence).from_layout


@pytest.mark.parametrize("sentence", [
    "Block with 200 µL of 5% normal goat serum.",
    "Add 100 uL TMB to every well of its row.",
    "Add 50 µL of 2x substrate to every lysate and blank well.",
])
def test_a_reagent_for_every_well_stays_one_trough(sentence):
    assert not _second(sentence).from_layout
