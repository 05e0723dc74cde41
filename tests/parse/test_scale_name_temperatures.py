"""A temperature written with the scale's name alone ("25 centigrade", "37 Celsius"), as a kit
translated from another language writes it, is read in °C (plateflow/parse/temperatures.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.temperatures import find_temperatures

START = "Add 50 µL of sample to each well. "


@pytest.mark.parametrize("text, celsius", [
    ("Incubate the plate at 37 Celsius for 1 h.", 37),
    ("Keep the plate 20 min at 30 centigrade.", 30),
    ("Incubate 15 min at 4 Centigrade, in the dark.", 4),
    ("Leave the plate at twenty-five centigrade for 10 min.", 25),
])
def test_the_incubation_keeps_its_temperature(text, celsius):
    waits = [s for s in parse_protocol(START + text).instrument if s.op == "incubate"]
    assert len(waits) == 1 and waits[0].temperature_c == celsius


@pytest.mark.parametrize("text", [
    "the Celsius scale", "a Celsius thermometer", "centigrade units", "37 cells",
])
def test_no_number_before_the_scale_is_no_temperature(text):
    assert find_temperatures(text) == []
