"""A time with its tolerance ("6 h ± 30 min", "6 h +/- 30 min", "60 ± 5 min", a LIMS's
"6 h, 37 C TOL +/- 30 min") is one range around the time: not "6 h or more" (the "+" of
"+/-" read as "or longer" made 6-12 h) and not a second, 30 min wait."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.model.quantities import Range
from plateflow.parse import parse_protocol
from plateflow.parse.quantities import find_durations


@pytest.mark.parametrize("text, low, high", [
    ("incubate 6 h +/- 30 min at 37 °C", 19800, 23400),
    ("incubate 60 ± 5 min", 3300, 3900),
    ("stimulation: 4 h, 37 C, TOL +- 15 min", 13500, 15300),
    ("develop 30 min (tolerance ± 2 min) in the dark", 1680, 1920),
])
def test_a_time_and_its_tolerance_are_one_range(text, low, high):
    hits = find_durations(text)
    assert len(hits) == 1
    assert isinstance(hits[0].value, Range)
    assert (hits[0].value.min, hits[0].value.max) == (low, high)


@pytest.mark.parametrize("text", [
    "incubate 1 h + 30 min more", "incubate 30 min, then 5 min", "read after 2 h+ of drying"])
def test_other_plus_signs_are_no_tolerance(text):
    assert not any(isinstance(h.value, Range) and h.value.nominal for h in find_durations(text))


@pytest.mark.parametrize("line", [
    "- Incubate the plate 6 h +/- 30 min at 37 °C.",
    "- Stimulate, incubator 3, 6 h, 37 C TOL +/- 30 min",
    "- Incubate the plate for 360 ± 30 min at 37 °C.",
])
def test_the_wait_of_a_tolerance_is_one_incubation(line):
    text = f"- Add 10 uL of stimulus to each well.\n{line}\n- Read luminescence.\n"
    waits = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert len(waits) == 1
    assert (waits[0].duration_s.min, waits[0].duration_s.max) == (19800, 23400)
