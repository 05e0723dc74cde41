"""Forms of checklists, answer keys and lab notes: upper-case roman step numbers, a tool named
before the verb with no comma, a step's name as its label, a header that gives the wells'
final volume, loading a reader's program, "pre-" verbs, and the liquid a dilution series moves."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.labware import strip_fronted_instrument
from plateflow.parse.verbs import lemma

_TITLE = "Titration practical\n\n"


def _ops(text: str) -> list[tuple]:
    return [(s.op, getattr(s, "reagent", None), getattr(s, "volume_ul", None))
            for s in parse_protocol(_TITLE + text).instrument]


def test_upper_case_roman_numbers_are_list_marks_not_names():
    text = ("IV.  Add 100 uL of blocking buffer to every well.\n"
            "IX.  Add 50 uL of substrate to every well.\n"
            "X.   Add 50 uL of stop solution to every well.\n"
            "XII) Read at 450 nm.\n")
    ops = _ops(text)
    assert [o[1] for o in ops[:3]] == ["blocking buffer", "substrate", "stop solution"]
    assert ops[3][0] == "read"


@pytest.mark.parametrize("sentence, rest", [
    ("With the multichannel take 100 uL from column 1 into column 2.",
     "take 100 uL from column 1 into column 2."),
    ("Using a P300 multichannel pipette add 50 µL of buffer to each well, then wait.",
     "add 50 µL of buffer to each well, then wait."),
    ("With a multichannel pipette, dispense 50 ul TMB into all wells.",
     "dispense 50 ul TMB into all wells."),
    ("Using the 8-channel pipette, add 20 µL of conjugate.", "add 20 µL of conjugate."),
])
def test_a_tool_before_the_verb_is_context_with_or_without_a_comma(sentence, rest):
    assert strip_fronted_instrument(sentence) == rest


def test_a_manner_before_the_verb_is_no_tool():
    assert strip_fronted_instrument("With gentle agitation incubate 1 h.") == \
        "With gentle agitation incubate 1 h."


@pytest.mark.parametrize("label", ["Serial dilution", "Sample addition", "Plate washing"])
def test_a_step_name_as_label_is_no_liquid(label):
    text = (f"Add 100 µL of serum to column 1.\n{label}: with the multichannel take 50 µL from "
            "column 1 into column 2.\n")
    ops = _ops(text)
    assert ops[1][:2] == ("transfer", "serum")


@pytest.mark.parametrize("header", [
    "clear 96-well flat-bottom plate, 100 uL final; reader = Synergy H1",
    "Black 384-well plate, 20 µl in total per well.",
    "Assays were run in black 96-well plates at a final volume of 200 µL.",
])
def test_a_header_giving_the_final_volume_is_no_addition(header):
    ops = _ops(f"{header}\nAdd 50 µL of sample to each well.\n")
    assert ops == [("dispense", "sample", 50.0)]


@pytest.mark.parametrize("sentence", [
    "Meanwhile set the reader to 30 C and load the kinetic protocol.",
    "Load the ELISA program on the reader.",
    "Load method ABS450 in the software.",
])
def test_loading_a_program_moves_no_liquid(sentence):
    assert _ops(f"Add 50 µL of sample to each well.\n{sentence}\n") == [
        ("dispense", "sample", 50.0)]


def test_a_liquid_named_protocol_buffer_is_still_loaded():
    assert _ops("Load 100 µL of protocol buffer into each well.\n") == [
        ("dispense", "protocol buffer", 100.0)]


@pytest.mark.parametrize("word, base", [
    ("pre-dilute", "dilute"), ("pre-diluted", "dilute"), ("pre-filled", "fill"),
    ("pre-visit", None), ("pre-run", None)])
def test_pre_verbs_are_their_base_verb_when_it_is_work(word, base):
    assert lemma(word) == base


def test_bench_dilution_with_pre_is_manual():
    parsed = parse_protocol(_TITLE + "Meanwhile pre-dilute each serum 1:100 in dilution buffer in "
                            "a tube (5 uL serum + 495 uL).\nAdd 100 uL of serum to each well.\n")
    assert [s.op for s in parsed.instrument] == ["dispense"]
    assert len(parsed.manual) == 1


def test_a_dilution_series_moves_what_its_first_column_holds():
    """A liquid prepared at the bench earlier ("Virus is diluted ...") is not what the series
    across the plate moves: the serum put into column 1 is."""
    text = ("Virus is diluted to 4 HAU per 25 µL the same morning.\n"
            "Add 50 µL of serum into column 1.\n"
            "Take 25 µL from column 1 into column 2, mix, then 2 into 3 and so on up to "
            "column 6.\n")
    ops = _ops(text)
    assert ops[1][:2] == ("transfer", "serum")
