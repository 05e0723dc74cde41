"""A reader that injects and then integrates the signal: the dispense, then the read.

Luminometer texts say the read with verbs of the signal ("the luminescence is integrated
for 10 s", "count the light output 1 s per well") and put the injection and the read in one
sentence, often with the reader or its injector as the subject; "after a 2 s delay" there
is a time phrase, not a condition.  Sentences written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.clauses import split_clauses
from plateflow.parse.verbs import clause_verb

FIRST = "Procedure\n1. Add 20 uL of lysis buffer to each well.\n2. Incubate for 15 min at RT.\n3. "


@pytest.mark.parametrize("sentence, volume", [
    ("Place the plate in the luminometer. For each well in turn, injector 1 dispenses 100 uL "
     "of LAR, and after a 2 s delay the luminescence is integrated for 10 s.", 100),
    ("Put the plate into the luminometer; the injector adds 50 uL of substrate to each well "
     "and the light output is integrated over 5 s.", 50),
    ("Move the plate to the reader, the injector then dispenses 30 uL of reagent into each "
     "well and the luminescence is integrated for 2 s.", 30),
    ("Load the plate into the plate reader, inject 25 uL of reagent into each well and count "
     "the luminescence for 0.5 s per well.", 25),
])
def test_the_injection_comes_before_the_read_it_starts(sentence: str, volume: int) -> None:
    steps = parse_protocol(FIRST + sentence + "\n").instrument[2:]
    assert [type(s) for s in steps if not isinstance(s, DispenseStep | ReadStep)] in ([], [
        type(steps[1])])  # at most the stated short delay between them
    dispense, read = steps[0], steps[-1]
    assert isinstance(dispense, DispenseStep) and dispense.volume_ul == volume
    assert isinstance(read, ReadStep) and read.mode == "luminescence"
    assert not dispense.reagent.endswith(",")


@pytest.mark.parametrize("sentence", [
    "Count the cells in a hemocytometer.",
    "Integrate the peak areas in the analysis software.",
])
def test_counting_or_integrating_something_else_is_no_read(sentence: str) -> None:
    protocol = parse_protocol(FIRST + sentence + "\n")
    assert not [s for s in protocol.instrument if isinstance(s, ReadStep)]


@pytest.mark.parametrize("clause, lemma", [
    ("after a 2 s delay the luminescence is integrated for 10 s", "integrate"),
    ("After 5 min the plate is read at 450 nm", "read"),
    ("after 30 seconds incubation the signal is measured", "measure"),
])
def test_a_time_phrase_after_after_is_no_condition(clause: str, lemma: str) -> None:
    hit = clause_verb(clause)
    assert hit is not None and hit.lemma == lemma


def test_a_real_condition_still_hides_its_verb() -> None:
    assert clause_verb("when the antibody is added the plate is shaken") is None


@pytest.mark.parametrize("sentence, pieces", [
    ("the injector adds 50 uL of substrate to each well and the light output is integrated "
     "over 5 s.", 2),
    ("Add 50 uL of substrate to each well and the plate is incubated for 5 min.", 2),
    ("For 2 more washes, Step 7 and 8 are repeated.", 1),  # one subject
    ("The samples and the controls are added to the wells.", 1),  # no verb before "and"
    ("Add 100 uL of sample and the standard that was diluted in step 2.", 1),  # relative
])
def test_an_own_passive_after_a_step_is_a_clause_of_its_own(sentence: str, pieces: int) -> None:
    assert len(split_clauses(sentence)) == pieces
