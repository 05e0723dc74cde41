"""Liquids that come from the plate layout, and liquids named beside a well description
(issue 13, a reviewer's classes 1 and 4): "per map", "according to the plate map",
"into the designated wells"; "edge wells = 200 µL PBS only"; a hedge after the volume."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.per_layout import per_designated_wells, per_map, strip_per_map
from plateflow.parse.wells import line_wells

TITLE = "Viability run\n\n"
INNER = [f"{r}{c}" for r in "BCDEFG" for c in range(2, 12)]
RING = [f"{r}{c}" for r in "ABCDEFGH" for c in range(1, 13) if r in "AH" or c in (1, 12)]


def _dispenses(text: str) -> list[DispenseStep]:
    return [s for s in parse_protocol(TITLE + text).instrument if isinstance(s, DispenseStep)]


@pytest.mark.parametrize("line", [
    "- pipette 80 µL of the inhibitor titration into C3-F10 per map",
    "- add 80 µL test articles to C3-F10 as laid out in the layout",
    "- dispense 80 µL compound series into C3-F10 according to the plate map",
    "- transfer 80 µL drug dilutions to C3-F10 following the plate layout",
])
def test_explicit_wells_per_map_take_the_layout_liquids(line):
    first = _dispenses(line + "\n- add 10 µL dye to C3-F10\n")[0]
    assert first.from_layout and first.reservoir is None
    assert first.target == [f"{r}{c}" for r in "CDEF" for c in range(3, 11)]


@pytest.mark.parametrize("line", [
    "1. Pipette 40 µL of the treatments into the wells according to the plate map.",
    "1. Add 40 µL of each compound dilution into the designated wells.",
    "1. Dispense 40 µL test substances per the plate layout.",
    "1. Load 40 µL of the inhibitors into their assigned wells.",
])
def test_map_phrases_without_wells_draw_from_the_layout(line):
    first = _dispenses(line + "\n2. Add 20 µL detection mix to every well.\n")[0]
    assert first.from_layout and first.volume_ul == 40
    assert first.target == "sample_like"


@pytest.mark.parametrize("line", [
    "1. Add 50 µL substrate into the designated wells.",
    "1. Add 50 µL of conjugate to their assigned wells.",
    "1. Add 50 µL of the detection antibody into the designated wells.",
])
def test_an_assay_reagent_into_designated_wells_stays_one_trough(line):
    first = _dispenses(line + "\n2. Read at 450 nm.\n")[0]
    assert not first.from_layout


def test_per_map_phrases_are_recognised_and_stripped():
    assert per_map("to B2-G11 per map; col 2 = vehicle")
    assert per_map("as shown in the plate diagram")
    assert not per_map("mapped out by hand") and not per_map("a map of the deck is below")
    assert per_designated_wells("into the designated wells")
    assert strip_per_map("to C3-F10 per the plate map") == "to C3-F10"


@pytest.mark.parametrize("line, liquid, wells", [
    ("- edge wells (row A, row H, col 1, col 12) = 180 µL PBS only, to stop evaporation",
     "PBS", RING),
    ("- perimeter wells: 150 µL sterile water (no cells)", "sterile water", RING),
    ("- columns 1 and 12 = 200 µL of culture medium only", "culture medium",
     [f"{r}{c}" for r in "ABCDEFGH" for c in (1, 12)]),
    ("- the outer wells = 100 µL DPBS, no cells here", "DPBS", RING),
])
def test_a_well_description_names_the_liquid_after_the_volume(line, liquid, wells):
    first = _dispenses(line + "\n- add 20 µL dye to B2-G11\n")[0]
    assert first.reagent == liquid
    assert sorted(first.target) == sorted(wells)


def test_two_lines_joined_by_and_are_two_lines_not_a_range():
    assert len(line_wells("columns 1 and 12")) == 16
    assert len(line_wells("columns 1 & 12")) == 16
    assert line_wells("rows A and H") == [f"A{c}" for c in range(1, 13)] + \
        [f"H{c}" for c in range(1, 13)]
    assert len(line_wells("columns 1-12")) == 96


@pytest.mark.parametrize("sentence, liquid", [
    ("Then add 250 µL or so of Coomassie reagent to every well.", "Coomassie reagent"),
    ("Add 200 µL, give or take, of Bradford dye to each well.", "Bradford dye"),
    ("Add 150 µL or thereabouts of the BCA working reagent to every well.",
     "BCA working reagent"),
])
def test_a_hedge_after_the_volume_keeps_the_reagent_name(sentence, liquid):
    steps = _dispenses("Add 5 µL of each standard to the wells.\n" + sentence + "\n")
    assert steps[-1].reagent == liquid
    assert not any("not named" in w for w in steps[-1].warnings)


def test_inner_wells_per_map_with_layout_notes_is_one_layout_dispense():
    text = ("- take off the old medium from B2-G11\n"
            "- add 90 µL treatments in medium to B2-G11 per map; col 2 = DMSO, col 11 = toxin\n"
            "- 37 °C 48 h\n")
    dispenses = _dispenses(text)
    assert len(dispenses) == 1
    assert dispenses[0].from_layout and dispenses[0].target == INNER
