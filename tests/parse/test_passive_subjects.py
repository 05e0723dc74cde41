"""A passive clause's subject is the liquid: a purpose before it and the words of its amount
after it are no part of its name (wordings of our own)."""

from __future__ import annotations

import pytest

from plateflow.parse.parser import parse_protocol


def _added(sentence: str):
    steps = parse_protocol("Assay\nAdd 50 µL sample to each well. " + sentence).instrument
    return steps[1]


@pytest.mark.parametrize(("sentence", "name"), [
    ("For specificity controls, 1 µL of inhibitor was added to column 12.", "inhibitor"),
    ("As a background control, 50 µL of buffer was added to column 12.", "buffer"),
    ("For the blank wells, the substrate (100 µL) was added to wells H11 and H12.",
     "substrate"),
])
def test_a_purpose_before_a_passive_subject_is_no_part_of_the_name(sentence: str,
                                                                    name: str) -> None:
    assert _added(sentence).reagent == name


@pytest.mark.parametrize(("sentence", "name"), [
    ("Lysate corresponding to 20 µg of protein, in 50 µL lysis buffer, was pipetted into "
     "each well.", "Lysate"),
    ("Add serum equivalent to 5 µL (50 µL of a 1:10 dilution) to each well.", "serum"),
    ("Add 50 µL of lysate normalized to 1 mg/mL protein to each well.", "lysate"),
])
def test_the_words_of_an_amount_are_no_part_of_the_name(sentence: str, name: str) -> None:
    assert _added(sentence).reagent == name
