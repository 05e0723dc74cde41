"""A step table that is a schedule (issue 13): its "Time" column says when a row is done
("Day 2, 09:00", "Day 1 → Day 2", "Tue morning"), which is no wait of the plate, and its
"Notes" column holds the writer's remarks, of which only the first sentence may say how the
row's step is done ("orbital shaker, 300 rpm")."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ReadStep,
    RemoveStep,
)
from plateflow.parse import parse_protocol

_HEADER = "| Time | Action | Volume | Notes |\n|---|---|---|---|\n"


@pytest.mark.parametrize("first, second, third", [
    ("Day 1, ~15:30", "Day 1 → Day 2", "Day 2, 08:30"),
    ("D1", "D1 - D2", "D2"),
    ("Mon afternoon", "Mon → Tue", "Tue morning"),
])
def test_a_time_column_of_days_is_no_wait(first, second, third):
    text = ("Reporter assay\n\n" + _HEADER
            + f"| {first} | Seed cells | 80 µL/well | 20 000 cells per well |\n"
            + f"| {second} | Incubate o/n, 37 °C | - | - |\n"
            + f"| {third} | Add substrate | 50 µL | - |\n"
            + f"| {third} | Read luminescence | - | - |\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, DispenseStep, ReadStep]
    wait = steps[1].duration_s
    assert (wait.min, wait.max) == (28800, 86400) if hasattr(wait, "min") else wait >= 28800
    assert steps[1].temperature_c == 37


def test_a_time_column_of_durations_still_times_the_row():
    text = ("Reporter assay\n\n| Step | Action | Time |\n|---|---|---|\n"
            "| 1 | Add 50 µL substrate to each well | - |\n"
            "| 2 | Incubate at room temperature | 20 min |\n"
            "| 3 | Read luminescence | - |\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]
    assert steps[1].duration_s == 1200


@pytest.mark.parametrize("remark", [
    "Cells should look spread out by then. If they are not, check the incubator CO2.",
    "Keep the lid on. Someone may have to remove the plate early, ask first.",
    "Done in the warm room. Never let the cells dry; aspirate them one row at a time.",
])
def test_remarks_after_a_notes_cells_first_sentence_make_no_step(remark):
    text = ("Reporter assay\n\n" + _HEADER
            + "| Day 1 | Seed cells | 80 µL/well | 20 000 cells per well |\n"
            + f"| Day 1 → Day 2 | Incubate o/n, 37 °C | - | {remark} |\n"
            + "| Day 2 | Add substrate | 50 µL | - |\n"
            + "| Day 2 | Read luminescence | - | - |\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, DispenseStep, ReadStep]
    assert not any(isinstance(s, RemoveStep) for s in steps)


@pytest.mark.parametrize("how, rpm", [
    ("Orbital shaker, 300 rpm. Lysates keep a week at -80 °C.", 300),
    ("On the plate shaker at 600 rpm. The reader may be booked, check first.", 600),
    ("500 rpm, covered. If the reader is busy, freeze the plate.", 500),
])
def test_a_notes_cells_first_sentence_says_how(how, rpm):
    text = ("Reporter assay\n\n" + _HEADER
            + "| Day 1 | Add lysis buffer | 20 µL | - |\n"
            + f"| Day 1 | Incubate 15 min | - | {how} |\n"
            + "| Day 1 | Read luminescence | - | - |\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]
    assert steps[1].duration_s == 900
    assert steps[1].shake_rpm == rpm
