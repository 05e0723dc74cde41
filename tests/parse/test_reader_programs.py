"""Readers named by model, a reader program told after a colon, cells lysed in the wells.
Sentences written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol

FIRST = "Procedure\n1. Add 20 uL of lysis buffer to each well.\n2. Incubate for 15 min at RT.\n3. "


def _steps(sentence: str) -> list:
    return parse_protocol(FIRST + sentence + "\n").instrument[2:]


@pytest.mark.parametrize("sentence", [
    "Place the plate in the SpectraMax and read the absorbance at 450 nm.",
    "Load the plate into the Synergy H1.",
    "Put the plate into the CLARIOstar.",
])
def test_a_reader_named_by_its_model_reads_the_plate(sentence: str) -> None:
    steps = _steps(sentence)
    assert [type(s) for s in steps] == [ReadStep]


@pytest.mark.parametrize("sentence, volume", [
    ('Load the plate into the GloMax and run protocol "LUC-INJ-100": injector 1 dispenses '
     "100 uL of Luciferase Assay Reagent per well, delay 2 s, integration 10 s.", 100),
    ("Run the reader protocol: injector 1 adds 50 uL of substrate to each well, then the "
     "luminescence is read for 1 s.", 50),
    ("Start program FLASH-2: the injector dispenses 25 uL of reagent into each well, "
     "integration 1 s.", 25),
])
def test_what_a_reader_program_does_after_its_colon_are_the_steps(sentence: str,
                                                                   volume: int) -> None:
    steps = _steps(sentence)
    assert isinstance(steps[0], DispenseStep) and steps[0].volume_ul == volume
    assert isinstance(steps[-1], ReadStep)
    assert [s for s in steps if isinstance(s, ReadStep)] == [steps[-1]]  # no read before it


@pytest.mark.parametrize("sentence, seconds, rpm", [
    ("Lyse on the orbital shaker at 400 rpm for 15 minutes at room temperature.", 900, 400),
    ("Let the cells lyse for 10 min on a plate shaker (300 rpm).", 600, 300),
    ("Allow the cells to lyse for 5 minutes at room temperature.", 300, None),
])
def test_lysis_in_the_wells_is_an_incubation(sentence: str, seconds: int,
                                             rpm: int | None) -> None:
    steps = _steps(sentence)
    assert [type(s) for s in steps] == [IncubateStep]
    assert steps[0].duration_s == seconds and steps[0].shake_rpm == rpm


def test_lysing_in_a_tube_is_bench_work() -> None:
    assert _steps("Lyse the cell pellet in a tube for 10 min on ice.") == []
