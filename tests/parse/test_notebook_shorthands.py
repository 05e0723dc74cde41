"""Three shorthands of lab notes and e-mails: hours with their minutes and no minute unit
("1h30"; parse/durations.py), an "at once" adverb of two words before the verb ("Straight
away add ..."; verbs._LEAD), and a seeding that names no liquid, which seeds cells
(read_liquids._SEEDING)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.durations import find_durations

PLATE = "Add 100 µL of medium to each well of a 96-well plate.\n"


@pytest.mark.parametrize("text, seconds", [
    ("Incubate for 1h30 at 37 °C.", 5400),
    ("Leave it 2 h 15 in the incubator.", 8100),
    ("Back to 37 °C for 3hrs45, then read.", 13500),
])
def test_hours_with_bare_minutes(text, seconds):
    assert [h.value for h in find_durations(text)] == [seconds]


@pytest.mark.parametrize("text, seconds", [
    ("Incubate 1 h 37 °C.", [3600]),
    ("1 h 30 min at RT", [5400]),
    ("shake 2 h 20 s", [7220]),
])
def test_a_number_after_the_hours_with_its_own_unit_is_no_minute(text, seconds):
    assert [h.value for h in find_durations(text)] == seconds


@pytest.mark.parametrize("lead", ["Straight away add", "Right away, add", "At once add",
                                  "Without delay add"])
def test_an_at_once_adverb_before_the_verb(lead):
    steps = parse_protocol(PLATE + f"{lead} 50 µL of stop mix to each well.\n").instrument
    assert [s.op for s in steps][-1] in {"dispense", "stop"}
    assert steps[-1].volume_ul == 50 and "stop mix" in steps[-1].reagent


@pytest.mark.parametrize("text", [
    "Seed 100 µL per well at 1e4 cells/well in a 96-well plate.\nIncubate 24 h at 37 °C.\n",
    "Seed 80 µL per well into the plate (5000 cells/well).\nIncubate overnight at 37 °C.\n",
    "Seed 25 µL per well of a 384-well plate.\nIncubate 24 h at 37 °C.\n",
])
def test_a_seeding_without_a_liquid_seeds_cells(text):
    first = parse_protocol(text).instrument[0]
    assert first.op == "dispense" and first.reagent == "cells"


def test_a_seeded_liquid_named_is_kept():
    text = "Seed 100 µL of HeLa suspension per well into a 96-well plate.\nIncubate 1 h.\n"
    assert parse_protocol(text).instrument[0].reagent == "HeLa suspension"


@pytest.mark.parametrize(("text", "seconds"), [
    ("10:00-11:00  incubator 37C, 1 h 11:00-11:15 reader", [3600.0]),
    ("incubate 2 h 15:00 read the plate", [7200.0]),
    ("shaker, 1 hr 09:30 next slot", [3600.0]),
])
def test_hours_before_a_clock_time_take_no_minutes_from_it(text, seconds):
    # a calendar's next slot ("11:00") is a time of day, not the minutes of "1 h"
    from plateflow.parse.quantities import find_durations
    assert [d.value for d in find_durations(text)] == seconds
