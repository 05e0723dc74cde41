"""A passive with its subject after the verb, as methods prose writes it and as a Dutch
"Aan elk putje werd 20 µl monster toegevoegd" reads in English: "To each well was added 20 µl
of sample", "Then was added 100 µL of substrate" - the volume and its liquid are what was
added (methods_prose.after_which).  Our own sentences in several wordings."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.methods_prose import after_which


@pytest.mark.parametrize("text, expected", [
    ("To each well was added 35 µl of diluted serum.",
     "35 µl of diluted serum was added to each well."),
    ("Then was added 60 µL of the detection reagent.",
     "Then 60 µL of the detection reagent was added."),
    ("Into the wells of row H were pipetted 15 µL blank buffer, and the plate was sealed.",
     "15 µL blank buffer were pipetted into the wells of row H, and the plate was sealed."),
])
def test_the_volume_after_the_verb_is_the_subject(text: str, expected: str) -> None:
    assert after_which(text) == expected


OPENING = "Coating antigen (100 µL) was added to the wells of a 96-well plate. "


@pytest.mark.parametrize("text, reagent, volume", [
    ("To each well was added 35 µl of diluted serum.", "diluted serum", 35),
    ("The plate was washed twice. Subsequently was dispensed 60 µL of detection reagent.",
     "detection reagent", 60),
    ("To all wells were added 80 µL substrate solution.", "substrate solution", 80),
])
def test_an_inverted_passive_is_a_named_addition(text: str, reagent: str,
                                                 volume: float) -> None:
    steps = parse_protocol(OPENING + text).instrument
    additions = [s for s in steps if isinstance(s, DispenseStep)][1:]  # after the opening's
    assert [(s.reagent, s.volume_ul) for s in additions] == [(reagent, volume)]


@pytest.mark.parametrize("text", [
    "The plate was washed with 300 µL PBS.",
    "Fifty microlitres were added to each well.",
    "To the side was added a note.",
])
def test_other_passives_are_left_alone(text: str) -> None:
    assert after_which(text) == text
