"""A short timed shake right before the read is the mix before the measurement, not a wait
(issue 13: blind set m; "shaker 10 min, 300 rpm" between the solvent and the read): a shake
with its time and speed; one the text calls an incubation, or one with a temperature, stays
a shaken wait."""

from __future__ import annotations

import pytest
from step_shapes import shake_ops

_ops = shake_ops


@pytest.mark.parametrize("shake, seconds, rpm", [
    ("Orbital shaker, 8 min, 450 rpm, plate covered with foil.", 480, 450),
    ("Shake the plate 10 minutes at 250 rpm so that the dye dissolves evenly.", 600, 250),
    ("Place the plate on a shaker for 5 min at 600 rpm.", 300, 600),
])
def test_a_short_shake_before_the_read_is_a_mix(shake, seconds, rpm):
    ops = _ops("Add 150 µL of isopropanol to each well.", shake, "Measure absorbance at 540 nm.")
    assert ops == [("dispense",), ("shake", seconds, rpm), ("read",)]


@pytest.mark.parametrize("wait", [
    "Incubate on the orbital shaker for 10 min at 300 rpm.",
    "Shake 10 min at 300 rpm at 37 °C.",
    "Shake the plate for 20 min at 300 rpm.",
])
def test_a_called_heated_or_long_shaken_wait_before_the_read_stays_a_wait(wait):
    ops = _ops("Add 100 µL of reagent to each well.", wait, "Read at 570 nm.")
    assert ops[1][0] == "incubate" and ops[1][2] == 300
