"""A strip of PCR tubes is tube work, not a strip of plate wells.  Texts written for these
tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.tube_strips import tube_strips_as_tubes

_READ_PART = ("\nPlate\n1. Add 150 uL water to each well of a clear 96-well plate.\n"
              "2. Add 50 uL of the cooled mixture to each well.\n3. Read at 540 nm.\n")


@pytest.mark.parametrize("bench", [
    "Reaction (in PCR strips)\n\n50 uL enzyme was mixed with 50 uL substrate in a PCR strip. "
    "Then 100 uL DNS was added and the strips were heated at 95 C for 5 min.\n",
    "Heating\n\nCombine 20 uL sample and 20 uL reagent in 8-strip tubes. Add 40 uL "
    "stop buffer to the strips and heat them 10 min at 90 C.\n",
    "Denaturation in 0.2 mL strips\n\n10 uL lysate plus 10 uL buffer per tube strip; then "
    "25 uL of reagent to each strip, 5 min at 95 C in the cycler.\n",
])
def test_the_strip_work_is_bench_work(bench: str) -> None:
    steps = parse_protocol(bench + _READ_PART).instrument
    assert [s.volume_ul for s in steps if isinstance(s, DispenseStep)] == [150, 50]
    assert not any(isinstance(s, IncubateStep) for s in steps)


def test_elisa_strips_stay_plate_strips() -> None:
    text = ("Dilute the samples in PCR strip tubes.\nPlace the ELISA strips in the frame.\n"
            "Add 100 uL sample to the strips.\n")
    out = tube_strips_as_tubes(text)
    assert "ELISA strips" in out and "to the strips" in out and "strip tubes" not in out
    assert len(out) == len(text)


def test_no_tube_strip_no_change() -> None:
    text = "Add 100 uL conjugate to each strip, incubate 1 h.\n"
    assert tube_strips_as_tubes(text) == text
