"""A role word with words before it names a group of that role ("the maximum-release
control wells", "the high control wells"); what goes there is an addition from a reservoir
unless its name says it is the group's own liquid (a role word or a sample matrix)."""

from __future__ import annotations

import pytest

from plateflow.compile.group_targets import resolve_selection
from plateflow.errors import LayoutError
from plateflow.model.layout_io import parse_layout_csv
from plateflow.model.selection import WellSelection
from plateflow.parse import parse_protocol
from plateflow.parse.group_targets import group_selection

TAIL = " Incubate 45 min at 37 °C. Read the absorbance at 490 nm."


def _first(sentence: str):
    return parse_protocol(sentence + TAIL).instrument[0]


@pytest.mark.parametrize("destination, group", [
    ("to the maximum-release control wells", "maximum-release control"),
    ("into the high control wells only", "high control"),
    ("to each positive control well", "positive control"),
])
def test_words_before_a_role_name_its_group(destination: str, group: str) -> None:
    found = group_selection(destination)
    assert isinstance(found, WellSelection)
    assert found.include == [group] and found.fallback == {group: ["controls"]}


@pytest.mark.parametrize("destination, role", [
    ("to the control wells", "controls"),
    ("to the remaining standard wells", "standards"),
    ("to the 8 sample wells", "samples"),
])
def test_words_that_do_not_narrow_a_role_leave_it_whole(destination: str, role: str) -> None:
    assert group_selection(destination) == role


@pytest.mark.parametrize("sentence, liquid", [
    ("Add 10 µL of 10X Lysis Buffer to the maximum-release control wells.", "Lysis Buffer"),
    ("Add 10 µL of lysis solution to the high control wells.", "lysis solution"),
    ("Pipette 20 µL of 2% Triton X-100 into the positive control wells only.", "Triton X-100"),
])
def test_another_liquid_sent_to_a_group_is_an_addition(sentence: str, liquid: str) -> None:
    step = _first(sentence)
    assert not step.from_layout and step.reservoir is not None
    assert liquid in step.reagent and "(control)" not in step.reagent
    assert isinstance(step.target, WellSelection)


@pytest.mark.parametrize("sentence", [
    "Add 50 µL of positive control serum to the positive control wells.",
    "Add 50 µL of the diluted sera to the high control wells.",
    "Aliquot 5 µL of assay buffer into each background control well.",  # a blank
])
def test_the_groups_own_liquid_stays_the_layouts(sentence: str) -> None:
    assert _first(sentence).from_layout


CONTROLS = ("well,role,level,sample,group\n"
            "A1,control,,,spontaneous\nA2,control,,,spontaneous\n"
            "B1,control,,,maximum-release control\nB2,control,,,maximum-release control\n"
            "C1,sample,,S1,\nC2,sample,,S2,\n")


def test_a_named_group_reaches_its_wells_only() -> None:
    chosen = group_selection("to the maximum-release control wells")
    assert resolve_selection(parse_layout_csv(CONTROLS), chosen) == ["B1", "B2"]


def test_a_group_the_layout_lacks_never_falls_back_to_a_role_split_into_groups() -> None:
    chosen = group_selection("to the high control wells")
    with pytest.raises(LayoutError, match="high control"):
        resolve_selection(parse_layout_csv(CONTROLS), chosen)


def test_a_group_the_layout_lacks_falls_back_to_a_role_without_groups() -> None:
    layout = parse_layout_csv(CONTROLS.replace(",spontaneous", ",").replace(
        ",maximum-release control", ","))
    assert resolve_selection(layout, group_selection("to the high control wells")) == [
        "A1", "A2", "B1", "B2"]
