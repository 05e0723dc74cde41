"""Where a methods sentence puts the wells: fronted before who added what ("Into the reaction
wells we added ..."), carried to a liquid "followed by" in the same sentence, and kept whole
when a bracketed aside holds a semicolon or wraps onto the next line."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

_TITLE = "Kinase assay\n\n"
_COLS_1_2 = [f"{row}{col}" for col in (1, 2) for row in "ABCDEFGH"]


def _steps(text: str) -> list[tuple]:
    return [(s.reagent, s.volume_ul, s.target if isinstance(s.target, list) else None)
            for s in parse_protocol(_TITLE + text).instrument if s.op == "dispense"]


@pytest.mark.parametrize("sentence", [
    "Into columns 1-2 we then added 50 µL of inhibitor.",
    "To columns 1 and 2, we added 50 µl of inhibitor.",
    "In columns 1-2 I pipetted 50 uL of inhibitor.",
    "Into the test wells (columns 1-2) you then pipette 50 µL of inhibitor.",
])
def test_wells_named_before_who_added_the_liquid_are_its_wells(sentence):
    assert _steps(sentence) == [("inhibitor", 50.0, _COLS_1_2)]


def test_a_fronted_place_without_a_volume_is_left_to_the_readers():
    """ "In the wells we added the substrate": no quantity, nothing is moved."""
    from plateflow.parse.word_order import place_then_who
    assert place_then_who("In the wells we added the substrate.") == \
        "In the wells we added the substrate."


@pytest.mark.parametrize("sentence", [
    "Add 50 µL of inhibitor to columns 1-2, followed by 25 µL of enzyme.",
    "We added 50 µl of inhibitor into wells A1-H2, followed by 25 µl of enzyme.",
    "Into columns 1-2 we added 50 uL of inhibitor (1 µM final), followed by 25 uL of enzyme.",
])
def test_a_liquid_followed_by_another_goes_to_the_same_named_wells(sentence):
    wells = sorted(_COLS_1_2)  # (the name may keep its bracket: "inhibitor (1 µM final)")
    assert [(r.split(" (")[0], v, sorted(t)) for r, v, t in _steps(sentence)] == [
        ("inhibitor", 50.0, wells), ("enzyme", 25.0, wells)]


def test_a_followed_liquid_with_its_own_wells_keeps_them():
    steps = _steps("Add 50 µL of standard to columns 1-2, followed by 50 µL of buffer to the "
                   "blank wells.")
    assert steps[1][:2] == ("buffer (blank)", 50.0) and steps[1][2] is None


def test_a_liquid_followed_by_another_in_every_well_names_no_wells():
    assert _steps("Add 50 µL of inhibitor to each well, followed by 25 µL of enzyme.") == [
        ("inhibitor", 50.0, None), ("enzyme", 25.0, None)]


@pytest.mark.parametrize("text", [
    "Add 50 µL of compound (1 µM final; vehicle wells get DMSO) to columns 1-2.",
    "Add 50 µL of compound (1 µM final;\nvehicle wells receive DMSO) to columns 1-2.",
    "We added 50 µL of compound to columns 1-2 (1 µM final;\nthe vehicle wells got buffer "
    "with 0.1 % DMSO instead).",
])
def test_a_semicolon_inside_brackets_ends_neither_the_sentence_nor_the_clause(text):
    assert _steps(text) == [("compound", 50.0, _COLS_1_2)]


@pytest.mark.parametrize("sentence", [
    "In columns 1-2 put 50 µL of inhibitor.",
    "In columns 1 to 2, add 50 µL of inhibitor per well.",
    "Into columns 1 and 2 pipette 50 uL of inhibitor.",
])
def test_explicit_wells_named_before_an_imperative_are_its_wells(sentence):
    assert _steps(sentence) == [("inhibitor", 50.0, _COLS_1_2)]


def test_a_list_of_liquids_keeps_the_wells_for_all_of_it():
    steps = _steps("In columns 1 to 2, add 50 µL of the standards, of the samples or of the "
                   "blank per well, according to the plate map.")
    assert [(v, sorted(t)) for _, v, t in steps] == [(50.0, sorted(_COLS_1_2))]


@pytest.mark.parametrize("text, liquid", [
    ("Na coluna 12 colocar apenas 100 µL de meio sem células.", "medium"),
    ("Solubilizar o corante com 100 µL de metanol por poço.", "methanol"),
    ("Coloque 50 µL de etanol em cada poço.", "ethanol"),
])
def test_portuguese_putting_and_dissolving_words_are_read(text, liquid):
    steps = parse_protocol("Ensaio\n\nAdicione 100 µL de amostra em cada poço.\n" + text +
                           "\n").instrument
    assert liquid in steps[1].reagent and steps[1].volume_ul in (100.0, 50.0)
