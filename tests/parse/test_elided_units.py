"""A dictated volume whose unit is left out ("wash twice with 150 of PBS", "add 80 of the
detection reagent") is in the microlitres the text states its other volumes in (issue 13);
a count ("add 2 of the tablets", "3 of the plates") and a text in millilitres stay as they
are."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.elided_units import elided_units_as_microlitres

_START = ("So first put 50 microliters of medium into every well of the plate, and 50 "
          "microliters of sample on top.\n")


@pytest.mark.parametrize("sentence, kind, volume", [
    ("Then wash the wells twice with 150 of PBS, twice, yeah.", WashStep, 150),
    ("After that add 80 of the detection reagent to every well.", DispenseStep, 80),
    ("Column 12 just gets 40 of medium, that's the blank.", DispenseStep, 40),
])
def test_a_volume_said_without_its_unit_is_in_microlitres(sentence, kind, volume):
    steps = parse_protocol(_START + sentence + "\nRead the plate at 450 nm.\n").instrument
    said = [s for s in steps if isinstance(s, kind)][-1]
    assert said.volume_ul == volume


def test_a_count_of_things_is_no_volume():
    for said in ("Then add 2 of the tablets to the buffer.",
                 "Then put 10 of the wells' worth of stop solution in a trough.",
                 "Then add 96 of them, one per well."):
        text = _START + said + "\n"
        assert elided_units_as_microlitres(text) == text


def test_a_text_in_millilitres_is_left_alone():
    text = ("Put 0.1 ml of sample in each well and 50 microliters of buffer.\n"
            "Then add 100 of the reagent to every well; 50 microliters of stop after.\n")
    assert elided_units_as_microlitres(text) == text
