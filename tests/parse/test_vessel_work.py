"""Flask and dish work is bench work; replicate notes, drying and the liquid being diluted
(issue 13: what is plate work)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.vessels import is_replicate_note, is_vessel_work

TITLE = "Adhesion test\n\n"
FIRST = "- Add 80 µL of coating solution to each well and incubate 2 h at 37 °C.\n\n"


def _protocol(text: str):
    return parse_protocol(TITLE + FIRST + text)


@pytest.mark.parametrize("text", [
    "- Aspirate the medium from the cells in a T25 flask and add fresh warm medium. Return to "
    "the incubator for 20 min.\n\n",
    "- Rinse the culture dish with PBS, add 2 mL trypsin for 3 min and collect the cells.\n\n",
    "- Meanwhile feed the cells in the flask with 10 mL medium; put back at 37 °C for 1 h.\n\n",
])
def test_culture_vessel_work_is_manual(text):
    protocol = _protocol(text + "- Add 50 µL of cells to each well.\n")
    ops = [s.op for s in protocol.instrument]
    assert ops == ["dispense", "incubate", "dispense"]
    assert protocol.manual


@pytest.mark.parametrize("text, expected", [
    ("Wash the flask with PBS.", True),
    ("Pellet the cells from the T75 and resuspend.", True),
    ("Add 100 µL from the flask to each well.", False),
    ("Incubate the plate 30 min.", False),
])
def test_is_vessel_work(text, expected):
    assert is_vessel_work(text) is expected


@pytest.mark.parametrize("obj, expected", [
    ("in triplicate or quadruplicate.", True),
    ("in duplicate", True),
    ("replicates.", True),
    ("the wells with 100 µL antigen", False),
])
def test_replicate_notes(obj, expected):
    assert is_replicate_note(obj) is expected


def test_coat_in_triplicate_adds_no_second_dispense():
    protocol = parse_protocol(TITLE + "- Add 60 µL of antigen to the wells. Coat in "
                              "duplicate.\n- Incubate overnight at 4 °C.\n")
    assert [s.op for s in protocol.instrument] == ["dispense", "incubate"]


@pytest.mark.parametrize("text, seconds", [
    ("- Allow to dry for 10 min at room temperature.\n", 600),
    ("- Let the wells air-dry for 15 min.\n", 900),
    ("- Allow the dye to solubilize for 30 min on the bench.\n", 1800),
])
def test_drying_and_solubilizing_are_waits(text, seconds):
    steps = _protocol(text).instrument
    assert isinstance(steps[-1], IncubateStep) and steps[-1].duration_s == seconds


@pytest.mark.parametrize("prep, reagent", [
    ("Dilute 10% milk to 2% in PBS.", "milk"),
    ("Dissolve/dilute the capture peptide in water.", "capture peptide"),
    ("Dilute 5% casein 1:10 in TBS.", "casein"),
])
def test_the_liquid_just_diluted_is_the_next_addition(prep, reagent):
    steps = parse_protocol(TITLE + f"- {prep} Add 100 µL/well and incubate 1 h.\n").instrument
    assert isinstance(steps[0], DispenseStep) and reagent in steps[0].reagent


@pytest.mark.parametrize("text", [
    "- Gently add 100 µL of medium to each well (this is the wash). Invert the plate on a "
    "paper towel. Pull off the remaining liquid.\n",
    "- Add 150 µL PBS to each well. Invert the plate and remove the remaining wash solution.\n",
    "- Slowly add 120 µL of HBSS per well. Flick the plate and pull off the rest of the wash "
    "from each well.\n",
])
def test_an_addition_removed_as_a_wash_is_a_wash(text):
    steps = _protocol(text).instrument
    assert isinstance(steps[-1], WashStep) and steps[-1].volume_ul
    assert not isinstance(steps[-2], DispenseStep) or steps[-2].reagent == "coating solution"
