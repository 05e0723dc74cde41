"""A preparation said in the passive ("The lysis mix is made fresh in a tube") names the
liquid that a later "it", "that" or "them" adds (plateflow/parse/prepared_subject.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.context import ParseContext
from plateflow.parse.prepared_subject import note_prepared_subject

START = "Add 100 µL of cells to each well of a 96-well plate.\nIncubate overnight at 37 °C.\n"


@pytest.mark.parametrize("prep, add, liquid", [
    ("The lysis mix is made fresh in a tube.", "Add 20 µL of it per well.", "lysis mix"),
    ("Detection reagent was prepared in a falcon.", "Then pipette 15 µL of that per well.",
     "Detection reagent"),
    ("The inhibitor dilutions are combined in a deep-well block.", "Add 10 µL of them per well.",
     "inhibitor dilutions"),
])
def test_a_passive_preparation_names_the_pronoun(prep, add, liquid):
    steps = parse_protocol(START + prep + "\n" + add + "\n").instrument
    assert steps[-1].op == "dispense" and steps[-1].reagent == liquid


def test_a_passive_plate_step_names_nothing():
    ctx = ParseContext()
    note_prepared_subject(ctx, "The plate was washed three times")
    note_prepared_subject(ctx, "Everything is made up to the mark")
    assert not ctx.subject
