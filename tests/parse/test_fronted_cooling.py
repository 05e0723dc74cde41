"""A fronted cooling or resting time before the read ("After cooling for 10 min on the
bench, absorbance was read ...") is a wait of the plate before it (issue 13), as "After
1 h incubation, ..." is; the bench is no action word."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("sentence, seconds", [
    ("After cooling for 15 min on the bench, absorbance was read at 540 nm.", 900),
    ("After resting 5 min on the benchtop, the plate was read at 540 nm.", 300),
    ("After sitting for 20 min, read absorbance at 540 nm.", 1200),
])
def test_a_fronted_cooling_time_is_a_wait(sentence, seconds):
    text = ("1. Add 100 ul colour reagent to each well and incubate at 65 C for 30 min.\n"
            f"2. {sentence}\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, IncubateStep, ReadStep]
    assert steps[2].duration_s == seconds


def test_cooling_an_action_is_no_wait():
    text = ("1. Add 100 ul colour reagent to each well and incubate at 65 C for 30 min.\n"
            "2. After cooling the tubes of standard for 10 min, read absorbance at 540 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]
