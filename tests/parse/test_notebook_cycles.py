"""Notebook lines: a line in capitals that states a time ("- RT 15'") is a step, not a heading;
"ea." is each (well); a count after the emptying of a wash ("Wash plate, shake out, x3")
counts the wash's cycles (issue 13: line structure, incubation details)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, WashStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol

TITLE = "Biofilm notes\n\n- 100 ul culture to each well\n"


@pytest.mark.parametrize("line, seconds, celsius", [
    ("- RT 15'", 900, None),
    ("- 37C 1H", 3600, 37),
    ("* RT 10-15'", 600, None),  # a range: the robot's number is its lower end
])
def test_a_capitals_line_with_a_time_is_a_wait(line, seconds, celsius):
    steps = parse_protocol(TITLE + line + "\n- read OD 550\n").instrument
    wait = steps[1]
    assert isinstance(wait, IncubateStep) and resolve(wait.duration_s) == seconds
    if celsius is not None:
        assert wait.temperature_c == celsius


@pytest.mark.parametrize("line, reagent, volume", [
    ("- 125ul 0.1% CV ea. well", "0.1% CV", 125),
    ("- 50 µl stop ea.", "stop", 50),
    ("- 20 uL resazurin ea well", "resazurin", 20),
])
def test_ea_is_each_well(line, reagent, volume):
    steps = parse_protocol(TITLE + line + "\n- read OD 550\n").instrument
    added = steps[1]
    assert isinstance(added, DispenseStep) and added.reagent == reagent
    assert added.volume_ul == volume


@pytest.mark.parametrize("line, repeats", [
    ("- Wash plate, shake out, x3", 3),
    ("- rinse with PBS, tap dry, 3 times", 3),
    ("- Wash the wells with 200 µL PBS, blot on paper; twice", 2),
    ("- rinse: submerge the plate in water, shake out, x2", 2),
    ("- Wash 4 times, tap dry, x1", 4),  # the wash's own count stays
])
def test_a_count_after_the_emptying_counts_the_wash_cycles(line, repeats):
    steps = parse_protocol(TITLE + line + "\n- read OD 550\n").instrument
    washes = [s for s in steps if isinstance(s, WashStep)]
    assert len(washes) == 1 and washes[0].repeats == repeats
