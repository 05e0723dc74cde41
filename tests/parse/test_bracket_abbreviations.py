"""A full stop inside a short source remark abbreviates a word ("(res. A1)", "(rack pos. 4)"):
it ends no sentence (plateflow/parse/sentences.py, ``_inside_short_bracket``), so the reagent
keeps its name and the wells after the remark stay in the step."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.sentences import _split_sentences


def pieces(text: str) -> list[str]:
    return [text[a:b].strip() for a, b in _split_sentences(text)]


@pytest.mark.parametrize("text", [
    "Pipette 25 µL of lysis buffer (res. B3) into columns 1–6. Then tap the plate.",
    "Add 40 µL detection mix (trough pos. 2) to rows A–D. Then tap the plate.",
    "Put 15 µL of diluent (rack pos. 7) into wells A1–A6. Then tap the plate.",
    "Dispense 12 µL substrate (blk. col. 3) to all wells. Then tap the plate.",
])
def test_a_stop_inside_a_source_remark_ends_no_sentence(text):
    assert len(pieces(text)) == 2 and pieces(text)[1] == "Then tap the plate."


@pytest.mark.parametrize("text", [
    "Wash the plate (3 times). Add substrate.",  # the stop after the bracket: two sentences
    "Add 5 µL buffer (keep at 4 °C. Stable a week) to wells.",  # a sentence in the remark
    "Add 5 µL of X (see Fig. 2 and Table 3 of the insert) now. Then go.",  # closes far away
])
def test_other_stops_near_brackets_are_read_as_before(text):
    assert len(pieces(text)) == 2


@pytest.mark.parametrize("line, reagent, wells", [
    ("1. Add 25 µL of lysis buffer (res. B3) into wells A1-A3.", "lysis buffer",
     ["A1", "A2", "A3"]),
    ("1. Add 40 µL of detection mix (trough pos. 2) to wells B1-B2.", "detection mix",
     ["B1", "B2"]),
    ("1. Add 15 µL of diluent (rack pos. 7) to wells C1-C3.", "diluent", ["C1", "C2", "C3"]),
])
def test_the_step_keeps_its_reagent_and_wells(line, reagent, wells):
    step = parse_protocol(f"Robot run\n\n{line}\n2. Read absorbance at 450 nm.\n").instrument[0]
    assert step.reagent == reagent
    assert step.target == wells


@pytest.mark.parametrize("remark", ["(res. A4)", "(rack B2)", "(tube rack C1)",
                                    "(from trough 3)", "(resv 2)"])
def test_a_source_remark_is_no_part_of_the_name(remark):
    text = f"Robot run\n\n1. Add 30 µL of kinase mix {remark} to all wells.\n2. Read at 450 nm.\n"
    assert parse_protocol(text).instrument[0].reagent == "kinase mix"


@pytest.mark.parametrize("remark, name", [("(HRP)", "conjugate (HRP)"),
                                          ("(reagent B)", "conjugate (reagent B)")])
def test_a_remark_that_names_the_liquid_stays(remark, name):
    text = f"Robot run\n\n1. Add 30 µL of conjugate {remark} to all wells.\n2. Read at 450 nm.\n"
    assert parse_protocol(text).instrument[0].reagent == name
