"""A robot engineer's run summary tells what the machine does in the third person: the
parts that do it, a volume taken up and moved by a pronoun, a source named for its liquid,
column series and repeats over other columns (issue 13, robot-oriented texts)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.wells import line_wells

_FIRST = "Run summary\n\nThe robot adds 100 uL LB to all wells.\n"


def _dispenses(text: str) -> list[DispenseStep]:
    steps = parse_protocol(_FIRST + text + "\n").instrument
    assert all(isinstance(s, DispenseStep) for s in steps)
    return steps[1:]


def _columns(step: DispenseStep) -> list[int]:
    return sorted({int(w[1:]) for w in step.target})


@pytest.mark.parametrize("sentence", [
    "The 96-channel head dispenses 20 uL of LB into column 12.",
    "The Span-8 pod dispenses 20 uL of LB into column 12.",
    "Then the MCA96 head adds 20 uL of LB to column 12.",
    "The left pod delivers 20 uL of LB into column 12.",
])
def test_a_part_of_the_robot_is_the_subject_of_its_step(sentence):
    [step] = _dispenses(sentence)
    assert (step.reagent, step.volume_ul, _columns(step)) == ("LB", 20, [12])


@pytest.mark.parametrize("sentence", [
    "The pod aspirates 20 uL of LB from the reservoir and dispenses it into column 12.",
    "We took 20 ul of LB from the trough and added it to column 12.",
    "The head draws up 20 uL of LB from the reservoir, then dispenses it into column 12.",
    "The arm withdraws 20 uL of LB out of the trough and delivers it to column 12.",
])
def test_a_volume_taken_up_and_moved_by_a_pronoun_is_one_addition(sentence):
    [step] = _dispenses(sentence)
    assert (step.reagent, step.volume_ul, _columns(step)) == ("LB", 20, [12])


@pytest.mark.parametrize(("sentence", "liquid"), [
    ("The pod aspirates 20 uL from the 8 culture tubes and dispenses them into column 1.",
     "culture"),
    ("Transfer 20 uL from the lysate tubes to column 1.", "lysate"),
    ("Transfer 20 uL from the substrate trough to column 1.", "substrate"),
])
def test_a_source_named_for_its_liquid_names_the_addition(sentence, liquid):
    [step] = _dispenses(sentence)
    assert (step.reagent, step.volume_ul, _columns(step)) == (liquid, 20, [1])


def test_a_source_named_by_its_place_names_no_liquid():
    [step] = _dispenses("Transfer 20 uL from the matching reservoir position to column 1.")
    assert step.reagent != "matching"


@pytest.mark.parametrize(("text", "lines"), [
    ("columns 2, 3, ... up to column 11", list(range(2, 12))),
    ("columns 2, 3, ..., 11", list(range(2, 12))),
    ("columns 1, 2 … 6", list(range(1, 7))),
    ("columns 2, 4, ... 12", [2, 4, 6, 8, 10, 12]),
])
def test_a_column_series_written_by_its_ends_is_every_column_of_it(text, lines):
    assert sorted({int(w[1:]) for w in line_wells(text)}) == lines


def test_a_row_series_written_by_its_ends_is_every_row_of_it():
    assert sorted({w[0] for w in line_wells("rows B, C ... H")}) == list("BCDEFGH")


@pytest.mark.parametrize("repeat", [
    "New tips each time, it repeats that for columns 2, 3, ... up to column 11.",
    "Repeat for columns 2-11.",
    "This is repeated for columns 2 to 11, with fresh tips.",
])
def test_a_repeat_over_other_columns_widens_the_last_addition(repeat):
    [step] = _dispenses("The pod dispenses 20 uL of culture into column 1. " + repeat)
    assert _columns(step) == list(range(1, 12))


@pytest.mark.parametrize("sentence", [
    "Column 12 is the sterile blank: the pod adds 20 uL of LB to column 12.",
    "Blank column: the 8-channel dispenses 20 uL of LB into column 12.",
    "For the blanks: the robot pipettes 20 uL of LB into column 12.",
])
def test_a_label_before_the_robot_s_own_clause_is_context(sentence):
    [step] = _dispenses(sentence)
    assert (step.reagent, step.volume_ul, _columns(step)) == ("LB", 20, [12])
