"""A comma-bounded insert between the verb and its quantity ("Pipette, in duplicate, 50 µL of
X") is read as a qualifier after the object, never as the liquid (issue 13: sentence
splitting in real prose)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.word_order import move_fronted_inserts

TITLE = "Plate assay\n\n"


@pytest.mark.parametrize("sentence, reagent, volume", [
    ("Pipette, in duplicate, 50 µL of each standard into the wells.", "standard", 50),
    ("Add, to each well, 100 µL of the conjugate solution.", "conjugate solution", 100),
    ("Dispense, using a multichannel pipette, 75 µl of TMB substrate into every well.",
     "TMB substrate", 75),
    ("Then load, working quickly, 20 uL of assay buffer per well.", "assay buffer", 20),
])
def test_the_liquid_after_a_fronted_insert_is_named(sentence, reagent, volume):
    steps = parse_protocol(TITLE + f"1. {sentence}\n2. Read at 450 nm.\n").instrument
    assert isinstance(steps[0], DispenseStep)
    assert steps[0].reagent == reagent and steps[0].volume_ul == volume


def test_an_insert_that_names_wells_still_aims_the_step():
    steps = parse_protocol(TITLE + "1. Add, to wells A1-A6, 50 µL of diluent.\n"
                           "2. Read at 450 nm.\n").instrument
    assert isinstance(steps[0], DispenseStep) and steps[0].reagent == "diluent"
    assert set(steps[0].target) == {f"A{c}" for c in range(1, 7)}


def test_the_next_clause_keeps_its_own_step():
    text = move_fronted_inserts("Add, in triplicate, 25 µL of sample and incubate 10 min.")
    assert text == "Add 25 µL of sample, in triplicate and incubate 10 min."


@pytest.mark.parametrize("text", [
    "Samples, standards, 50 µL each.",  # no verb: a list of liquids
    "Wash, dry, 3 times.",  # no volume after the insert
    "Add, 50 µL buffer, 20 µL dye.",  # the 'insert' is a quantity of its own
    "Incubate, covered, 30 min at RT.",  # a duration, not a liquid's quantity
])
def test_other_comma_pairs_are_left_alone(text):
    assert move_fronted_inserts(text) == text
