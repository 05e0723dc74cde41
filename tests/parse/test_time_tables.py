"""A run sheet as a table of times and what happens: its time cells are when, its rows the
steps in order (issue 13, line structure and tables)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, ShakeStep
from plateflow.parse import parse_protocol
from plateflow.parse.ruled_columns import split_ruled_columns

_ROWS = [
    "Time          | What happens\n--------------+---------------------------------------\n"
    "T-30 min      | 10 uL lysis solution into the control wells. Plate back\n"
    "              | into the incubator.\nT-30 -> T+0   | 37 deg C, 5% CO2, 30 min\n"
    "T+0           | 50 uL reaction mix into each well (multichannel)\n"
    "T+0 -> T+20   | on the bench, room temp, covered in foil - 20 min\n"
    "T+20          | 50 uL stop solution into each well\n"
    "T+22          | into the reader, orbital shake 10 s\nT+25          | A490.\n",
    "When      | Step\nT-30 min  | Add 10 uL lysis solution to the control wells; back into\n"
    "          | the incubator at 37 C for 30 min.\nT+0       | Add 50 uL reaction mix to each "
    "well.\nT+0-T+20  | Leave 20 min at room temp in the dark.\nT+20      | Add 50 uL stop "
    "solution to each well.\nT+22      | Shake 10 s in the reader.\nT+25      | Read A490.\n",
    "Clock | Action\n09:00 | 10 uL lysis solution into the control wells, 37 C, 30 min\n"
    "09:30 | 50 uL reaction mix into each well\n09:31 | covered, room temperature, 20 min\n"
    "09:51 | 50 uL stop solution into each well\n09:53 | orbital shake 10 s in the reader\n"
    "09:55 | read A490\n",
]


@pytest.mark.parametrize("table", _ROWS)
def test_a_table_of_times_is_read_row_by_row(table):
    steps = parse_protocol("LDH release run sheet\n\n" + table).instrument
    kinds = [type(s) for s in steps]
    assert kinds == [DispenseStep, IncubateStep, DispenseStep, IncubateStep, DispenseStep,
                     ShakeStep, ReadStep]
    assert [steps[1].duration_s, steps[3].duration_s] == [1800, 1200]
    assert [s.volume_ul for s in steps if isinstance(s, DispenseStep)] == [10, 50, 50]


def test_two_procedures_side_by_side_are_still_read_column_by_column():
    rows = [("PLATE D", "PLATE A"), ("D.1 100 ul buffer in cols 2-8", "A.1 50 ul substrate"),
            ("D.2 50 ul sample to col 1", "A.2 incubate 10 min"),
            ("D.3 mix and move 50 ul along", "A.3 50 ul stop to all wells"),
            ("D.4 discard 50 ul from col 8", "A.4 read 405 nm")]
    text = "".join(f"{left:<32}|  {right}\n" for left, right in rows)
    assert split_ruled_columns(text) != text
