"""A wait said again by its duration with "the" is the incubation before it, not a second one
("Leave the lid on for the 30 min"); "a further 30 min", "the next 30 min" are new waits
(parse/same_wait.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

TEXT = ("Assay\n\n1. Add 100 µL substrate to each well.\n2. Incubate 30 min at 37 °C.\n"
        "3. {line}\n4. Read absorbance at 405 nm.\n")


def waits(line: str) -> list[float]:
    return [s.duration_s for s in parse_protocol(TEXT.format(line=line)).instrument
            if s.op == "incubate"]


@pytest.mark.parametrize("line", [
    "Keep the plate closed during the 30 min of the incubation.",
    "Leave the lid on for the 30 min.",
    "Keep it in the dark throughout the 30 min.",
])
def test_the_same_time_said_again_is_that_wait(line):
    assert waits(line) == [1800.0]


@pytest.mark.parametrize("line", [
    "Incubate a further 30 min.",
    "Then incubate for the next 30 min at 4 °C.",
    "Leave 30 min more.",
])
def test_a_new_wait_of_the_same_length_is_its_own(line):
    assert waits(line) == [1800.0, 1800.0]
