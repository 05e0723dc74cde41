"""'..., mix 5 times' after a pipetting step is pipette mixing, not a plate shake (issue 13)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ShakeStep, TransferStep
from plateflow.parse import parse_protocol

TITLE = "Robot dilution\n\n"


def _steps(text: str):
    return parse_protocol(TITLE + text).instrument


@pytest.mark.parametrize("text, cycles", [
    ("1. Dispense 40 µL of diluent into wells A1-A8, mix 4 times.", 4),
    ("1. Add 50 µL of buffer to wells A1-B1.\n2. Transfer 25 µL from A1 to B1 and mix the wells "
     "6 times.", 6),
    ("1. Pipette 10 µL of control into well C5, mix 2-4 times.", None),
])
def test_a_counted_mix_after_pipetting_is_pipette_mixing(text, cycles):
    steps = _steps(text)
    assert not any(isinstance(s, ShakeStep) for s in steps)
    pour = [s for s in steps if isinstance(s, DispenseStep | TransferStep)][-1]
    assert pour.mix_cycles >= 2
    if cycles:
        assert pour.mix_cycles == cycles


@pytest.mark.parametrize("text", [
    "1. Add 50 µL of reagent to each well; mix on the plate shaker 3 times for 10 s.",
    "1. Add 50 µL of reagent to each well and mix by tapping the plate 3 times.",
    "1. Add 50 µL of reagent to each well. Shake at 500 rpm for 1 min.",
])
def test_shaker_and_tapping_mixes_stay_off_the_pipette(text):
    pour = next(s for s in _steps(text) if isinstance(s, DispenseStep))
    assert pour.mix_cycles == 0
