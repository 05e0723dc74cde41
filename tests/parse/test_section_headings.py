"""A line that names a section by its action noun ("3. Read-out (day 3)", "Washing") is a heading
above the steps that do the work, not a step of its own (plateflow/parse/section_headings.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.section_headings import is_section_heading

STEPS = ("Add 100 µL of HRP conjugate to each well.\nIncubate 1 h at 37 °C.\n"
         "Wash 3 times with 300 µL PBS-T.\nAdd 100 µL TMB to each well.\n"
         "Incubate 15 min in the dark.\nRead the absorbance at 450 nm.\n")


def ops(text: str) -> list[tuple]:
    return [(s.op, getattr(s, "repeats", None)) for s in parse_protocol(text).instrument]


EXPECTED = ops(STEPS)


@pytest.mark.parametrize("heading", [
    "3. Read-out (day 3)", "4. Washing", "Incubation and reading", "Detection",
    "2. Incubation with the conjugate", "Day 2 - Washing and detection", "5) Readout:",
    "Washing (Day 2)",
])
def test_a_heading_above_the_steps_adds_no_step(heading):
    assert ops(f"{heading}\n{STEPS}") == EXPECTED


@pytest.mark.parametrize("text", [
    "1. Coating (day 1)\nAdd 100 µL of capture antibody to each well. Incubate overnight at 4 °C."
    "\n2. Washing\nWash the plate 3 times with 300 µL PBS-T.\n3. Detection\nAdd 100 µL of "
    "conjugate to each well and incubate 1 h.\n4. Read-out (day 3)\nRead at 450 nm.\n",
    "Coating - day 1\nAdd 100 µL of capture antibody to each well. Incubate overnight at 4 °C.\n"
    "Washing\nWash the plate 3 times with 300 µL PBS-T.\nIncubation with the conjugate\nAdd 100 "
    "µL of conjugate to each well and incubate 1 h.\nMeasurement\nRead at 450 nm.\n",
])
def test_numbered_and_bare_section_names_over_a_whole_protocol(text):
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == [
        "dispense", "incubate", "wash", "dispense", "incubate", "read"]
    assert protocol.instrument[2].repeats == 3
    assert protocol.instrument[0].reagent == "capture antibody"


@pytest.mark.parametrize("line, following", [
    ("Read-out (day 3)", "Add 100 µL TMB."), ("Washing", "3.1 Flick out the plate."),
    ("Detection", "- Add 100 µL conjugate."), ("Blocking (day 1)", None),
    ("Day 2: Incubation", "100 µL per well"),
])
def test_heading_form(line, following):
    assert is_section_heading(line, following)
    assert is_section_heading(line, following, numbered=True)


@pytest.mark.parametrize("line, following", [
    ("Wash the plate", "Add 100 µL TMB."),  # an imperative is a step
    ("Washing", "6. Add 100 µL of substrate."),  # a terse step of a numbered list
    ("Blocking", "200 µL per well, 1 h at RT"),  # the step and its details
    ("Incubation 1 h at RT", "Add 100 µL TMB."),  # a quantity: a terse step
    ("Incubate for one hour.", "Add 100 µL TMB."),
])
def test_not_a_heading(line, following):
    assert not is_section_heading(line, following, numbered=True)


def test_a_terse_numbered_step_list_keeps_its_noun_steps():
    text = ("1. Add 100 µL of sample to each well.\n2. Incubation 1 h at 37 °C\n"
            "3. Washing 3 times with PBS-T\n4. Add 100 µL TMB.\n5. Read at 450 nm.\n")
    assert [s.op for s in parse_protocol(text).instrument] == [
        "dispense", "incubate", "wash", "dispense", "read"]
