"""A well capacity the text states is plate information, and a limit of the run.

"Black low-volume 384-well plate, 25 µL maximum per well" is no addition of a liquid called
"maximum"; it says the wells hold 25 µL, and a plan that fills one beyond that is refused
naming the line, the well and the volume, though the platform's plate holds more.
"""

from __future__ import annotations

import pytest

from plateflow.loop import translate
from plateflow.model.layout import default_layout
from plateflow.parse import parse_protocol
from plateflow.parse.well_totals import stated_capacities

_CAPACITY_LINES = [
    "Black low-volume 384-well plate, 25 uL maximum per well.",
    "Half-area plate (max. 25 µL per well).",
    "Use a 384-well plate with a working volume of 25 µL per well.",
    "The wells hold 25 µL at most.",
]


@pytest.mark.parametrize("line", _CAPACITY_LINES)
def test_a_stated_capacity_is_no_dispense(line):
    protocol = parse_protocol(f"{line}\n1. Add 10 µL of sample to each well.\n"
                              "2. Read fluorescence at Ex 380 nm / Em 460 nm.\n")
    assert [getattr(s, "reagent", None) for s in protocol.instrument] == ["sample", None]
    assert stated_capacities(line) == [(25.0, 1, " ".join(line.split()))]


@pytest.mark.parametrize("line", [
    "Add 25 µL of sample to each well.",
    "Bring to a final volume of 25 µL per well.",   # a final volume is what the well ends at
    "Add up to 25 µL of diluent to each well.",
])
def test_volumes_that_are_no_capacity(line):
    assert stated_capacities(line) == []


@pytest.mark.parametrize("line", _CAPACITY_LINES[:3])
def test_a_plan_beyond_the_stated_capacity_is_refused(line):
    # (12 µL: a volume that falls off a 300 µL tip; 10 µL would be dispensed in contact, a
    # fresh tip per group, more tips than the deck holds for 384 wells: compile/drops.py)
    text = (f"Caspase\n\n{line}\n1. Add 20 µL of sample to each well.\n"
            "2. Add 12 µL of substrate to each well.\n"
            "3. Read fluorescence at Ex 380 nm / Em 460 nm.\n")
    record = translate(text, default_layout(384))
    assert not record.passed
    messages = [f.message for a in record.attempts for f in a.verdict.findings
                if f.check == "plate.stated_capacity"]
    assert messages and "at most 25 µL" in messages[0] and "32 µL" in messages[0]


def test_a_plan_within_the_stated_capacity_passes_that_check():
    text = (f"Caspase\n\n{_CAPACITY_LINES[0]}\n1. Add 10 µL of sample to each well.\n"
            "2. Add 12 µL of substrate to each well.\n"
            "3. Read fluorescence at Ex 380 nm / Em 460 nm.\n")
    record = translate(text, default_layout(384))
    assert not [f for a in record.attempts for f in a.verdict.findings
                if f.check == "plate.stated_capacity"]
