"""A comma between two words that describe one vessel ("into a clean, dry microplate") is no
clause break: "dry" there is an adjective, not the verb of a new step."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.clauses import split_clauses

TAIL = " Add 25 µL of Reagent A to each well. Incubate 15 min. Read at 750 nm."


@pytest.mark.parametrize("sentence", [
    "Pipet 5 µL of standards and samples into a clean, dry microplate.",
    "Load 20 µL of each standard and sample into a black, clear-bottom plate.",
    "Put 10 µL of the standards and samples into a new, sterile 96-well plate.",
])
def test_two_adjectives_of_one_vessel_keep_the_step_whole(sentence: str) -> None:
    assert split_clauses(sentence) == [sentence]
    first = parse_protocol(sentence + TAIL).instrument[0]
    assert isinstance(first, DispenseStep) and first.from_layout


@pytest.mark.parametrize("sentence, clauses", [
    ("Add the buffer, dry plate by tapping.", 2),
    ("Add 100 µL to each well, cover the plate and incubate.", 3),
    ("Put the samples in a new, empty tube rack, dry the plate and read.", 3),
])
def test_a_comma_before_a_verb_still_opens_a_clause(sentence: str, clauses: int) -> None:
    assert len(split_clauses(sentence)) == clauses
