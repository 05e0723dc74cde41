""""Put in 30 ℃ and react 15 min" (a translated kit insert): what is put in is a temperature,
the plate's place, not a liquid added to the wells (plateflow/parse/read_liquids.py).  Our
own sentences; "put in secondary antibody" still adds the liquid."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.bench import step_to_bench

TEXTS = [
    ("1. Add 50 µL substrate to every well.\n2. Put in 37 ℃ and react 20 min.\n", 1200, 37),
    ("Add 20 µL enzyme to each well. Put in 4 °C overnight for the reaction.", 28800, 4),
    ("Add 50 µL reagent per well. Put in 37 degrees C and react for 30 minutes.", 1800, 37),
]


@pytest.mark.parametrize(("text", "seconds", "celsius"), TEXTS)
def test_put_in_a_temperature_adds_nothing(text: str, seconds: float, celsius: float) -> None:
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep]
    bench = step_to_bench(steps[1]) or {}
    assert bench["duration_s"] >= seconds and bench["temperature_c"] == celsius


def test_put_in_a_liquid_still_adds_it() -> None:
    text = "Add 100 µL sample per well. Incubate 1 h. Put in secondary antibody."
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert [d.reagent for d in dispenses][-1].startswith("secondary antibody")
