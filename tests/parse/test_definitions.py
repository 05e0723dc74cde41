"""A quantity defined from the data ("Activity = slope of A405 vs time") is analysis, not a
step: it never becomes a second read."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

STEPS = ("1. Add 50 µL of sample to each well.\n2. Add 50 µL of pNPP substrate to each well.\n"
         "3. Read the absorbance at 405 nm every 5 min for 30 min.\n")


@pytest.mark.parametrize("line", [
    "4. Activity = slope of A405 vs time over the linear part.",
    "4. Viability (%) = mean of the treated wells / mean of the control wells at 405 nm.",
    "4. Net signal = difference between A405 and the blank wells.",
])
def test_a_definition_line_is_no_step(line):
    without = [s.op for s in parse_protocol("Kinetic assay\n" + STEPS).instrument]
    steps = parse_protocol("Kinetic assay\n" + STEPS + line + "\n").instrument
    assert [s.op for s in steps] == without and without.count("read") >= 1
