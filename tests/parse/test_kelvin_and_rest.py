"""Temperatures in kelvin and "rest" as a wait (issue 13: blind set m): "310.15 K" is 37 °C,
while "100k x g" and "300K cells" are no temperatures; "shake 1 min -> rest 1 min -> read"
is a shake, a wait and a read."""

from __future__ import annotations

import pytest

from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.quantities import find_temperatures


@pytest.mark.parametrize("text, celsius", [
    ("incubate 30 min at 298.15 K", 25.0), ("held at 303.15 kelvin", 30.0),
    ("chamber 310.15 K, let it settle", 37.0)])
def test_a_kelvin_temperature_reads_in_celsius(text, celsius):
    assert [t.value for t in find_temperatures(text)] == [celsius]


@pytest.mark.parametrize("text", ["spin 100k x g for 30 min", "seed 300K cells per well",
                                  "plate 250 K cells in 2 mL"])
def test_counts_and_forces_are_no_kelvin(text):
    assert find_temperatures(text) == []


@pytest.mark.parametrize("line", [
    "shake 1 min at 600 rpm -> rest 2 min -> read at 405 nm",
    "shake 1 min at 600 rpm, rest 2 min, then read at 405 nm",
    "orbital 600 rpm 00:01:00 shake -> rest 00:02:00 -> read 405 nm",
])
def test_rest_after_a_shake_is_a_wait(line):
    steps = parse_protocol(f"run\n- 100 uL substrate -> wells\n- {line}\n").instrument
    assert [s.op for s in steps] == ["dispense", "shake", "incubate", "read"]
    assert resolve(steps[2].duration_s) == 120


@pytest.mark.parametrize("line", [
    "Add 100 µL standards to column 1, rest with samples.",
    "Add 50 µL to column 1; rest: 50 µL sample",
    "Add 100 µL buffer to A1-A6; rest of the plate gets 100 µL sample.",
])
def test_the_rest_of_the_wells_is_no_wait(line):
    steps = parse_protocol(f"Procedure\n1. {line}\n2. Read at 450 nm.\n").instrument
    assert "incubate" not in [s.op for s in steps]
