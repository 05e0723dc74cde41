"""A purpose or a frame before a verbless addition ("To keep the outer wells moist, 200 uL PBS
in each outer well", "For background, 100 µL buffer in H11 and H12") is a remark of that
addition: the addition is read (it was lost, or dropped without a line after "For ...")
(parse/fronted_purposes.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.fronted_purposes import fronted_purpose_last


def added(line: str) -> list[tuple[str, float]]:
    protocol = parse_protocol(f"Assay\n\n1. Add 100 µL sample to each well.\n2. {line}\n"
                              "3. Read at 450 nm.\n")
    return [(s.reagent, s.volume_ul) for s in protocol.instrument[1:] if s.op == "dispense"]


@pytest.mark.parametrize(("line", "want"), [
    ("To keep the outer wells moist, 200 uL PBS in each outer well.", ("PBS", 200.0)),
    ("To prevent evaporation, 200 µL water into the edge wells.", ("water", 200.0)),
    ("For background, 100 µL buffer in H11 and H12.", ("buffer", 100.0)),
    ("To stop the reaction, 50 µL 2 N H2SO4 per well.", ("2 N H2SO4", 50.0)),
])
def test_the_addition_after_a_fronted_purpose_is_read(line, want):
    assert added(line) == [want]


@pytest.mark.parametrize("line", [
    "To stop the reaction, add 50 µL 2 N H2SO4 per well.",  # a main verb follows
    "To each well, 100 µL X.",  # a place, not a purpose
    "To the blank wells, 100 uL PBS.",
    "For 2 more washes, 300 µL each.",  # the frame counts something
])
def test_other_fronted_phrases_are_left_as_written(line):
    assert fronted_purpose_last(line) == line


@pytest.mark.parametrize("line", [
    "For the colour I use pNPP, 100 µl a well.",  # a clause with its own verb
    "For each sample, 50 uL of extract was mixed with 50 uL starch in a tube.",
    "For the blanks we take 100 µL buffer, 100 µL per well.",
])
def test_a_frame_before_a_sentence_with_its_own_verb_is_left(line):
    assert fronted_purpose_last(line) == line
