"""A source fronted before its verb ("From column 11 aspirate the extra 5 µL ...";
plateflow/parse/word_order.py, ``fronted_source_last``) is where the liquid leaves, and a
draw sent to the trash in the next clause with a verb the reader has no action for ("... and
drop it in the trash with the tips"; plateflow/parse/read_liquid_out.py) is a remove."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.word_order import fronted_source_last

RUN = ("Robot run\n\n1. Add 50 µL of diluent to wells B1-H3.\n"
       "2. Add 100 µL of top standard to wells A1-A3.\n3. {step}\n"
       "4. Read absorbance at 405 nm.\n")


def plate_ops(step: str) -> list[tuple[str, object]]:
    steps = parse_protocol(RUN.format(step=step)).instrument[2:-1]
    return [(s.op, getattr(s, "target", None)) for s in steps]


@pytest.mark.parametrize("step, wells", [
    ("From column 3 aspirate the extra 50 µL and drop it in the trash with the tips.",
     ["A3", "B3", "C3", "D3", "E3", "F3", "G3", "H3"]),
    ("From wells G1 and G2 remove 50 µL to waste.", ["G1", "G2"]),
    ("From row H, aspirate 25 µL and discard it.",
     [f"H{n}" for n in range(1, 13)]),
    ("Aspirate the surplus 50 µL from G2 and throw it into the waste.", ["G2"]),
])
def test_a_fronted_source_is_the_well_emptied(step, wells):
    assert plate_ops(step) == [("remove", wells)]


@pytest.mark.parametrize("text, moved", [
    ("From column 11 aspirate the extra 5 µL and drop it.",
     "aspirate the extra 5 µL from column 11 and drop it."),
    ("From A1-A3, take 10 µL of the mix.", "take 10 µL of the mix from A1-A3."),
    ("From row B remove the medium.", "remove the medium from row B."),
])
def test_the_source_goes_after_the_object(text, moved):
    assert fronted_source_last(text) == moved


@pytest.mark.parametrize("text", [
    "From now on, add 50 µL of X.",  # no place
    "From column 2 the chain goes on to column 11.",  # no taking verb
    "From row A add 10 µL to row B.",  # an addition: read as written
])
def test_other_fronted_froms_stay(text):
    assert fronted_source_last(text) == text
