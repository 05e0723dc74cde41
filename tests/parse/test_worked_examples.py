"""A worked example between the steps ("Example calculation. A well rises by 0.21 A550 in
30 min ...") shows how a result is computed (issue 13): none of its sentences is a step,
though they name a wavelength, a time or a volume."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("example", [
    "Example calculation. The blank well rises by 0.120 A405 in 20 min, the sample well by "
    "0.480. The change is 0.360 per 20 min.",
    "Worked example: a sample well reads 0.95 A405 after 20 min at 37 C; 50 ul of it holds "
    "1.9 nmol of product.",
    "Sample calculation - if the standard gives 1.20 A405 in 20 min, 0.60 A405 is half of "
    "it, read from the curve.",
])
def test_a_worked_example_makes_no_step(example):
    text = ("Phosphatase activity\n\n"
            "1. Add 50 ul sample to each well.\n"
            "2. Incubate 20 min at 37 C.\n"
            "3. Read absorbance at 405 nm.\n\n"
            f"    {example}\n\n"
            "Report the activity per mg protein.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]


def test_a_step_that_names_a_calculation_is_still_read():
    text = ("Phosphatase activity\n\n"
            "1. Add 50 ul sample to each well (see the calculation below for the volume).\n"
            "2. Incubate 20 min at 37 C.\n"
            "3. Read absorbance at 405 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]
