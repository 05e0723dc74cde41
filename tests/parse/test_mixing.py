"""Mixing by pipetting (issue 13): its own operation on the dispense, never a shake; the
compiler mixes each group with the tips that dispensed and never returns them to the
reservoir."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.layout import default_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import (
    DispenseStep,
    ReservoirAssignment,
    ShakeStep,
    StructuredProtocol,
)
from plateflow.model.render import step_text
from plateflow.parse import parse_protocol

TITLE = "Assay\n\n"


def _steps(text: str):
    return parse_protocol(TITLE + text).instrument


@pytest.mark.parametrize("text, cycles", [
    ("Add 20 µL of buffer to each well. Mix by pipetting up and down 3 times.", 3),
    ("Add 50 µL of sample to each well and mix by pipetting up and down 5 times.", 5),
    ("Add 20 µL of buffer to each well. Pipette up and down twice to mix.", 2),
    ("Dispense 30 µl of reagent into wells A1-A6, then homogenize by repeated pipetting 4 times.",
     4),
])
def test_pipette_mixing_belongs_to_its_dispense(text, cycles):
    steps = _steps(text)
    assert not any(isinstance(s, ShakeStep) for s in steps)
    (step,) = steps
    assert isinstance(step, DispenseStep) and step.mix_cycles == cycles


def test_mixing_without_a_count_assumes_three_and_says_so():
    (step,) = _steps("Add 20 µL of buffer to each well. Mix gently by pipetting.")
    assert step.mix_cycles == 3
    assert any("cycles is not stated" in w for w in step.warnings)


@pytest.mark.parametrize("text", [
    "Add 20 µL of buffer to each well. Mix the plate on a shaker for 1 min.",
    "Add 20 µL of buffer to each well. Mix gently by tapping the plate.",
])
def test_mixing_the_plate_is_still_a_shake_and_no_pipette_mix(text):
    steps = _steps(text)
    assert steps[0].mix_cycles == 0 and isinstance(steps[1], ShakeStep)


def test_the_rendered_step_reads_back_with_its_mixing():
    step = DispenseStep(reagent="capture antibody", volume_ul=25, target=["A1", "A2"],
                        mix_cycles=4)
    (back,) = _steps(step_text(step))
    assert back.mix_cycles == 4 and back.target == ["A1", "A2"]


def test_the_compiler_mixes_each_group_and_takes_fresh_tips_before_the_reservoir():
    protocol = StructuredProtocol(instrument=[
        DispenseStep(reagent="buffer", volume_ul=50, target="all"),
        DispenseStep(reagent="antibody", volume_ul=25, target="all", mix_cycles=3)],
        reservoirs=[ReservoirAssignment(reservoir=1, reagent="buffer"),
                    ReservoirAssignment(reservoir=2, reagent="antibody")])
    commands = compile_protocol(protocol, default_layout(), load_platform("bioforge")).commands
    ops = [c.op for c in commands]
    mixes = [i for i, op in enumerate(ops) if op == "MIX"]
    assert mixes and all(commands[i].cycles == 3 for i in mixes)
    assert all(ops[i - 1] == "DISPENSE" for i in mixes)  # right after its dispense, same tips
    for i in mixes:
        following = ops[i + 1:]
        if "ASPIRATE" in following:  # a later draw for the next group comes on fresh tips
            assert "INSTALL" in following[:following.index("ASPIRATE")]
    assert commands[mixes[0]].volume_ul <= 75  # never more than the well holds


@pytest.mark.parametrize("second", [
    "Do not mix by pipetting. Shake the plate for 10 s.",
    "Mix by pipetting? No, shake the plate for 10 s instead.",
    "Avoid pipetting up and down. Shake the plate for 10 s instead.",
])
def test_a_denied_pipette_mix_is_none(second):
    steps = _steps(f"Add 20 µL of buffer to each well. {second}")
    assert steps[0].mix_cycles == 0
    assert any(isinstance(s, ShakeStep) for s in steps)
