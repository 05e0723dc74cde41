"""A buffer put on top of what the blank wells already hold ("Blank well add additional 30uL
buffer", "a further 50 µL", "an extra 20 uL") is an addition from a reservoir, named as the
buffer; a buffer to the blanks said plainly stays the blanks' own liquid
(parse/additions.py, lexicon/additions.yaml top_up)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

HEAD = ("Assay\n\n1. Add 50 uL sample to the sample wells and 50 uL buffer to the blank "
        "wells.\n2. {line}\n3. Read at 540 nm.\n")


@pytest.mark.parametrize(("line", "name"), [
    ("Blank well add additional 30uL buffer working liquid (because it has no enzyme).",
     "buffer working liquid"),
    ("Add a further 50 µL of assay buffer to the blank wells.", "assay buffer"),
    ("Pipette an extra 20 uL diluent into each blank well.", "diluent"),
])
def test_a_top_up_of_the_blanks_is_a_reservoir_addition(line, name):
    step = parse_protocol(HEAD.format(line=line)).instrument[2]
    assert step.op == "dispense" and not step.from_layout and step.target == "blanks"
    assert step.reagent == name


def test_a_buffer_to_the_blanks_said_plainly_is_their_own_liquid():
    step = parse_protocol(HEAD.format(line="Add 100 µL assay buffer to the blank wells.")
                          ).instrument[2]
    assert step.from_layout and step.target == "blanks"
