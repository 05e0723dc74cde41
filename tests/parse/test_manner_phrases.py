"""How a liquid goes in is no liquid: "dispense slowly down the wall", "straight away".

A notebook writes how the addition is done after it or in a clause of its own ("Dispense
slowly down the wall", "Add gently along the well wall"); such a clause adds nothing, and a
liquid's name loses a manner tail ("medium slowly down the wall" is medium) or a lead of
time ("straight away 50 µL fresh medium" is fresh medium).
"""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

_PREFIX = "1. Add 100 µL of sample to each well.\n"


def _after_prefix(sentence: str) -> list:
    steps = parse_protocol(f"{_PREFIX}2. {sentence}\n3. Read at 450 nm.\n").instrument
    return steps[1:-1]


@pytest.mark.parametrize("sentence", [
    "Dispense slowly down the wall.",
    "Add gently along the well wall.",
    "Pipette slowly down the side of the well.",
])
def test_a_clause_that_says_only_how_adds_nothing(sentence):
    assert _after_prefix(sentence) == []


@pytest.mark.parametrize("sentence, liquid", [
    ("Dispense 50 µL of medium slowly down the wall.", "medium"),
    ("Add 100 µL PBS gently.", "PBS"),
    ("Add straight away 50 uL fresh SF-DMEM per well.", "fresh SF-DMEM"),
    ("Add right away 100 µL of stop solution to each well.", "stop solution"),
    ("Add 100 µL of slow-release buffer to each well.", "slow-release buffer"),
])
def test_a_liquid_keeps_its_name_without_the_manner(sentence, liquid):
    steps = _after_prefix(sentence)
    assert len(steps) == 1 and isinstance(steps[0], DispenseStep)
    assert steps[0].reagent == liquid
