"""A short timed shake just before a wait is the mixing before it (issue 13): "shaker 5' @
500 rpm" / "inc RT 60'", "Mix on a plate shaker 5 min, then incubate 1 h" are a shake and
an incubation; a long shake, or a shake the text calls an incubation, is the wait itself;
a note's "shaker 3 min" after an addition is a shake of its own."""

from __future__ import annotations

import pytest
from step_shapes import shake_ops

from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol

_ops = shake_ops


@pytest.mark.parametrize("shake", [
    "Mix on a plate shaker 5 min at 500 rpm, then incubate 60 min at RT.",
    "Shake 5 min at 500 rpm. Incubate 1 h at 37 °C.",
    "Plate on the shaker, 6 min at 500 rpm. Leave 1 h at room temperature.",
])
def test_a_short_shake_before_a_wait_is_a_mix(shake):
    ops = _ops("Add 50 µL of sample to each well.", shake, "Read at 450 nm.")
    assert ops[1][0] == "shake" and ops[1][2] == 500.0
    assert ops[2][0] == "incubate" and ops[2][1] == 3600


@pytest.mark.parametrize("shake", [
    "Shake the plate for 30 min at 500 rpm. Incubate 1 h at RT.",
    "Incubate 5 min on the shaker at 500 rpm. Incubate 1 h at RT.",
    "Shake 8 min at 500 rpm at 37 °C. Incubate 1 h at RT.",
])
def test_a_long_or_named_wait_stays_an_incubation(shake):
    ops = _ops("Add 50 µL of sample to each well.", shake, "Read at 450 nm.")
    assert ops[1][0] == "incubate" and ops[1][2] == 500.0


def test_a_shake_before_a_read_is_a_mix_too():
    # once kept a wait; four benchmark writers label it the mix before the read (issue 13)
    ops = _ops("Add 50 µL of sample to each well.", "Shake 5 min at 500 rpm.", "Read at 450 nm.")
    assert ops[1] == ("shake", 300, 500.0)


@pytest.mark.parametrize("line, seconds", [
    ("50 µL stop, shaker 3' @ 500 rpm", 180), ("100 µl TMB; shaker 2 min at 400 rpm", 120),
    ("50 µl stop solution, shaker 30 s", 30)])
def test_a_notes_shaker_with_a_time_is_a_shake(line, seconds):
    steps = parse_protocol(f"- 50 µl samples into wells\n- {line}\n- read 450 nm\n").instrument
    assert [s.op for s in steps] == ["dispense", "dispense", "shake", "read"]
    assert resolve(steps[2].duration_s) == seconds


def test_a_shaker_speed_in_a_wait_stays_the_waits():
    steps = parse_protocol("- 100 ul samples per well\n- 2h RT, shaker 400 rpm, sealed\n"
                           "- read 450 nm\n").instrument
    assert steps[1].op == "incubate" and steps[1].shake_rpm == 400.0 and steps[1].covered
