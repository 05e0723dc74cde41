"""Waits said with another verb: "continue to incubate 45 min", "keep shaking 5 min", "culture
24 h" on a plate in use, and a wait told in two clauses ("Put the plate back in the 37 °C
incubator, culture 24 h") - each one incubation, never lost (issue 13: incubation details)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.word_order import continued_action


def _waits(sentence: str) -> list[IncubateStep]:
    text = (f"Cell assay\n\n1. Add 100 µL of cells to each well.\n2. {sentence}\n"
            "3. Read at 490 nm.\n")
    return [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]


@pytest.mark.parametrize("sentence, seconds, celsius", [
    ("Continue to incubate for 45 min at 37 °C.", 2700, 37),
    ("Continue incubating 45 min.", 2700, None),
    ("continue incubate 45 min in 37 ℃ incubator.", 2700, 37),
    ("Continue the incubation for 1 h.", 3600, None),
    ("Culture 24 h at 37 °C.", 86400, 37),
    ("Put the plate back to the 37 ℃ incubator, culture 24 h (or as long as needed).", 86400, 37),
    ("Return the plate to the incubator and incubate for 30 min at 37 °C.", 1800, 37),
])
def test_the_wait_is_one_incubation_with_its_time(sentence, seconds, celsius):
    waits = _waits(sentence)
    assert len(waits) == 1 and resolve(waits[0].duration_s) == seconds
    if celsius is not None:
        assert waits[0].temperature_c == celsius


def test_keep_shaking_is_a_shaken_wait():
    steps = parse_protocol("Plate assay\n\n1. Add 100 µL of dye to each well.\n"
                           "2. Keep shaking for 5 min at 300 rpm.\n3. Read at 490 nm.\n"
                           ).instrument
    assert any(getattr(s, "shake_rpm", None) == 300 or getattr(s, "speed_rpm", None) == 300
               for s in steps)


@pytest.mark.parametrize("text", [
    "Continue with step 5.", "Continue to the next section.", "Keep the plate covered.",
])
def test_continue_without_a_plate_action_is_left_alone(text):
    assert continued_action(text) == text
