"""A project plan's task table, Gantt style ("ID  Task  Start  Dur.  Mon  Tue ..."): each task
is one step, its wrapped lines with it; the start column and the bars are no part of it; the
duration column is a wait's own time ("Drug exposure" 72 h) and only planning for a task of
hands (the 45 min a person takes to seed)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, ShakeStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.plan_tables import plan_tables_as_items

PLANS = [
    # IDs, a start column, weekday bars, a task wrapped over two lines
    ("Plan: viability run, week 12\n\n"
     "ID   Task                              Start       Dur.     Mon  Tue  Wed  Thu\n"
     "---  --------------------------------  ----------  -------  ---- ---- ---- ----\n"
     "A1   Dispense 8,000 cells in 80 uL     Mon 09:00   40 min   █\n"
     "     medium per well\n"
     "A2   Adherence, 37 °C                  Mon 09:40   20 h     ███\n"
     "A3   Add 20 uL 5x compound per well    Tue 08:00   25 min        █\n"
     "A4   Compound exposure, 37 °C          Tue 08:30   48 h          ██████████\n"
     "A5   Add 100 uL detection reagent      Thu 08:30   10 min                  █\n"
     "     per well\n"
     "A6   Orbital mixing                    Thu 08:40   3 min                   ▌\n"
     "A7   Read luminescence                 Thu 08:55   20 min                  ▌\n"
     "---  --------------------------------  ----------  -------  ---- ---- ---- ----\n"),
    # no ID column, a "Duration" and a "Begin" column, week-day numbers as the calendar
    ("Schedule of the reporter plates (3 plates)\n"
     "Task                               Begin     Duration   D1   D2   D3\n"
     "Seed 4,000 cells in 90 uL per well  D1 10:00  1 h        █\n"
     "Attachment at 37 °C                 D1 11:00  18 h       ██\n"
     "Add 10 uL drug per well             D2 09:00  30 min          █\n"
     "Drug treatment at 37 °C             D2 09:30  72 h            ████\n"
     "Add 50 uL lysis reagent per well    D3 09:30  15 min               █\n"
     "Mix on the orbital shaker           D3 09:45  2 min                ▌\n"
     "Measure luminescence                D3 10:00  30 min               ▌\n"),
    # an "Activity" column, a start column only (no bars)
    ("Work plan - inhibitor panel\n"
     "No.  Activity                             Start      Time\n"
     "1    Dispense 75 uL cell suspension       08:00      50 min\n"
     "     into each well\n"
     "2    Recovery in the incubator, 37 °C     08:50      24 h\n"
     "3    Add 25 uL 4x inhibitor per well      day 2      20 min\n"
     "4    Inhibitor exposure at 37 °C          day 2      96 h\n"
     "5    Add 100 uL substrate per well        day 6      10 min\n"
     "6    Shake the plate                      day 6      2 min\n"
     "7    Read luminescence                    day 6      15 min\n"),
]


@pytest.mark.parametrize("text", PLANS)
def test_each_task_of_a_plan_is_one_step(text):
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, DispenseStep, IncubateStep,
                                        DispenseStep, ShakeStep, ReadStep]


@pytest.mark.parametrize("text, waits, shake", [
    (PLANS[0], [72000, 172800], 180), (PLANS[1], [64800, 259200], 120),
    (PLANS[2], [86400, 345600], 120)])
def test_the_duration_column_is_a_waits_own_time_only(text, waits, shake):
    steps = parse_protocol(text).instrument
    assert [resolve(s.duration_s) for s in steps if isinstance(s, IncubateStep)] == waits
    assert [s.duration_s for s in steps if isinstance(s, ShakeStep)] == [shake]


@pytest.mark.parametrize("text", PLANS)
def test_a_plan_table_keeps_its_lines(text):
    out = plan_tables_as_items(text)
    assert out.count("\n") == text.count("\n")
    assert "█" not in out and "▌" not in out


@pytest.mark.parametrize("text", [
    # a step table: its "Time" column is each step's own time, with no start and no calendar
    "Step  Task                         Time\n1     Incubate at 37 °C            30 min\n",
    # two columns of prose that happen to say "task"
    "Task  and  duration  are  planned  by  the  group.\n",
    "Owner: J. Doe     Resource: hood 2\n",
])
def test_other_tables_are_left_alone(text):
    assert plan_tables_as_items(text) == text
