"""A plate sent back to an incubator for a time is an incubation ("return" is a move of the
plate, like "place" and "put"), and pre-warming the plate is a plate wait; the same verbs on
reagents or steps stay off the plate."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.parse import parse_protocol

BEFORE = "Viability assay\nAdd 100 µL of medium to each well.\n"


def _after_first(sentence: str) -> list:
    return parse_protocol(BEFORE + sentence).instrument[1:]


@pytest.mark.parametrize(("sentence", "seconds", "celsius", "co2"), [
    ("Return the plate to the CO2 incubator (37 °C, 5 % CO2) for 48 hours.", 172800, 37, True),
    ("Return the plates to the humidified incubator at 37 °C for 24 h.", 86400, 37, False),
    ("Then return the microplate to the 5% CO2 incubator for 72 h at 37 °C.", 259200, 37, True),
])
def test_returning_the_plate_to_an_incubator_is_an_incubation(sentence, seconds, celsius, co2):
    (step,) = _after_first(sentence)
    assert isinstance(step, IncubateStep)
    assert step.duration_s == seconds and step.temperature_c == celsius
    assert ("CO2" in (step.atmosphere or "")) is co2


@pytest.mark.parametrize(("sentence", "seconds", "celsius"), [
    ("Pre-warm the plate 5 min at 30 °C.", 300, 30),
    ("Prewarm the plate for 10 min at 37 °C.", 600, 37),
    ("Pre-warm the microplate at 25 °C for 15 minutes.", 900, 25),
])
def test_pre_warming_the_plate_is_a_plate_wait(sentence, seconds, celsius):
    (step,) = _after_first(sentence)
    assert isinstance(step, IncubateStep)
    assert step.duration_s == seconds and step.temperature_c == celsius


@pytest.mark.parametrize("sentence", [
    "Return unused reagents to 2-8 °C storage.",
    "Return the kit components to the refrigerator.",
    "Pre-warm the substrate to room temperature for 30 min.",
])
def test_the_same_verbs_on_reagents_stay_manual(sentence):
    protocol = parse_protocol(BEFORE + sentence)
    assert len(protocol.instrument) == 1
    assert any(sentence.rstrip(".") in m.text for m in protocol.manual)
