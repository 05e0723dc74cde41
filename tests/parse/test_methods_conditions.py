"""A methods section's fronted condition ("Protected from light, fluorescence was read ...")
and its passive start of a reaction ("Reactions were started by adding 25 µL of X").
Sentences written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol

FIRST = "Procedure\n1. Add 20 uL of enzyme to each well.\n2. "


def _steps(sentence: str) -> list:
    return parse_protocol(FIRST + sentence + "\n").instrument[1:]


@pytest.mark.parametrize("sentence", [
    "After 30 min at 37 C, protected from light, fluorescence was read (excitation 535 nm, "
    "emission 587 nm).",
    "Protected from light, fluorescence was read on a CLARIOstar (excitation 535 nm, emission "
    "587 nm, gain 1200).",
    "Kept in the dark, the fluorescence was measured (excitation 535 nm, emission 587 nm).",
])
def test_a_fronted_condition_keeps_the_read_whole(sentence: str) -> None:
    reads = [s for s in _steps(sentence) if isinstance(s, ReadStep)]
    assert [(r.excitation_nm, r.emission_nm) for r in reads] == [(535, 587)]


@pytest.mark.parametrize("sentence, step", [
    ("Protected from light, the plate was incubated for 20 min at RT.", IncubateStep),
    ("In the dark, 100 uL of TMB was added to each well.", DispenseStep),
    ("Covered, incubate for 1 h at RT.", IncubateStep),
])
def test_the_step_after_a_fronted_condition_is_read(sentence: str, step: type) -> None:
    assert [type(s) for s in _steps(sentence)] == [step]


@pytest.mark.parametrize("sentence, liquid, volume", [
    ("Reactions were started by adding 25 uL of detection mix to each well.", "detection mix",
     25),
    ("The reaction was initiated by the addition of 10 uL of ATP.", "ATP", 10),
    ("The enzyme reaction is started with 50 uL of substrate.", "substrate", 50),
])
def test_a_reaction_started_by_an_addition_is_that_addition(sentence: str, liquid: str,
                                                            volume: int) -> None:
    steps = _steps(sentence)
    assert isinstance(steps[0], DispenseStep)
    assert (steps[0].reagent, steps[0].volume_ul) == (liquid, volume)
