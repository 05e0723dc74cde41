""""Let the reader mix it for 5 s", "you will let the reader shake the plate": a person who
lets an instrument do the step says the instrument's step (plateflow/parse/verbs.py
``_SUBJECTS``)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

START = "1. Add 50 µL of sample to each well.\n2. "


def ops(text: str) -> list[tuple[str, float | None]]:
    return [(s.op, getattr(s, "duration_s", None)) for s in
            parse_protocol(START + text + "\n3. Read at 405 nm.\n").instrument]


@pytest.mark.parametrize("text, seconds", [
    ("Let the reader shake the plate for 10 s.", 10),
    ("You will let the reader mix it for 5 s (orbital, medium).", 5),
    ("We let the reader shake it for 20 s, orbital.", 20),
    ("Have the shaker mix the plate for 30 s.", 30),
])
def test_the_instruments_step_is_read(text, seconds):
    assert ops(text) == [("dispense", None), ("shake", seconds), ("read", None)]


def test_letting_the_plate_sit_is_still_a_wait():
    assert [op for op, _ in ops("Let the plate sit for 5 min.")] == \
        ["dispense", "incubate", "read"]
