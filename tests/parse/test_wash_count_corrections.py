"""A later correction of a wash count: "the wash after the conjugate step is 5x, not 3x".

A chat or a revised note corrects one wash below the method ("sorry - the wash after the
HRP is 5x not 3x, the others stay"); the method still says 3x.  The named wash (the first
of the old count after that addition, or "the last wash") takes the new count; without a
name every wash of the old count does; a wash of another count is left alone.
"""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol

_METHOD = ("Add 100 µL sample to each well, 1 h RT.\n"
           "Wash 3x with 300 µL PBST.\n"
           "Add 100 µL HRP conjugate to each well, 30 min RT.\n"
           "Wash 3x with 300 µL PBST.\n"
           "Add 100 µL TMB, 15 min, then read at 450 nm.\n")


def _washes(text: str) -> list[int]:
    return [s["repeats"] for s in to_bench(parse_protocol(text))["instrument"]
            if s["op"] == "wash"]


@pytest.mark.parametrize("correction", [
    "Sorry, correction: the wash after the HRP conjugate step is 5x not 3x.",
    "update - the washes following the HRP are 5 times, not 3 times",
    "One more thing: the last wash should be 5x, not 3x.",
])
def test_the_named_wash_takes_the_new_count(correction: str) -> None:
    assert _washes(f"{_METHOD}{correction}\n") == [3, 5]


def test_an_unnamed_wash_correction_changes_every_wash_of_the_old_count() -> None:
    assert _washes(f"{_METHOD}Correction: the wash is 4x, not 3x.\n") == [4, 4]


@pytest.mark.parametrize("correction", [
    "Correction: the wash is 6x, not 2x.",
    "Note: the wash after the substrate step is 5x, not 3x.",
])
def test_a_correction_that_fits_no_wash_changes_none(correction: str) -> None:
    assert _washes(f"{_METHOD}{correction}\n") == [3, 3]
