"""A destination said before a line's liquid names the wells, never the liquid.

"Into E2-G2 (max release), 10 uL 10X lysis buffer, 37 C, 45 min" was a dispense of an
"unnamed reagent"; "To the blank wells, 100 uL PBS" was dropped (its "To" read as a
purpose); "Into columns 3-24, 10 uL of X was dispensed" lost its liquid the same way.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.fronted_places import fronts_a_place, is_fronted_place, without_fronted_place

_BEFORE = "Cell assay\n\nAdd 100 uL of medium to each well.\nIncubate for 1 hour at 37 C.\n"


def _after(line: str) -> list:
    return parse_protocol(f"{_BEFORE}{line}\n").instrument[2:]


@pytest.mark.parametrize(("line", "reagent", "volume", "wells"), [
    ("Into E2-G2 (max release), 10 uL 10X lysis buffer, 37 C, 45 min", "lysis buffer", 10.0,
     ["E2", "F2", "G2"]),
    ("In A1-A3, 5 uL digitonin, 37 C, 30 min", "digitonin", 5.0, ["A1", "A2", "A3"]),
    ("In columns 11-12 (controls), 25 uL of DMSO, 30 min at 37 C", "DMSO", 25.0,
     [f"{r}{c}" for c in (11, 12) for r in "ABCDEFGH"]),
])
def test_a_fronted_place_before_a_verbless_addition(
        line: str, reagent: str, volume: float, wells: list[str]) -> None:
    dispense, wait = _after(line)
    assert (dispense.op, dispense.reagent, dispense.volume_ul) == ("dispense", reagent, volume)
    assert dispense.target == wells
    assert wait.op == "incubate" and wait.temperature_c == 37.0


@pytest.mark.parametrize("line", [
    "To the blank wells, 100 uL PBS",
    "To all blank wells, 100 uL PBS per well",
    "Into the blank wells, 100 uL of PBS",
])
def test_a_line_opening_with_to_a_place_is_read(line: str) -> None:
    steps = _after(line)
    assert [s.op for s in steps] == ["dispense"]
    assert steps[0].volume_ul == 100.0 and "PBS" in steps[0].reagent


@pytest.mark.parametrize(("sentence", "reagent"), [
    ("Into columns 3-12, 10 uL of compound X was dispensed.", "compound X"),
    ("To all sample wells, 50 uL of detection reagent was added.", "detection reagent"),
    ("In A1-H2, 20 uL of the inhibitor mix were pipetted.", "inhibitor mix"),
])
def test_a_fronted_place_before_a_passive(sentence: str, reagent: str) -> None:
    steps = _after(sentence)
    assert [s.op for s in steps] == ["dispense"] and steps[0].reagent == reagent


@pytest.mark.parametrize(("text", "place"), [
    ("To the blank wells, 100 uL PBS", True),
    ("Into E2-G2 (max release), 10 uL X", True),
    ("To keep the outer wells moist, 200 uL PBS", False),  # a purpose: it opens with a verb
    ("To ensure even coating, shake", False),  # no place noun
    ("In the dark, 100 uL TMB", False),
])
def test_fronts_a_place(text: str, place: bool) -> None:
    assert fronts_a_place(text) is place


def test_the_place_alone_and_without_it() -> None:
    assert is_fronted_place("Into E2-G2 (max release),")
    assert not is_fronted_place("2nd Ab 1:5000,")
    assert without_fronted_place("In columns 3-4, 10 uL of X") == "10 uL of X"
    assert without_fronted_place("10 uL of X") == "10 uL of X"
