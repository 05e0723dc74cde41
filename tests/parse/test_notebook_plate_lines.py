"""A notebook's plate lines: a results heading with numbers in its remark, times seen in the
data, a colon remark mapping rows to values, and two aimed volumes on two lines of one item
(wordings of our own)."""

from __future__ import annotations

import pytest

from plateflow.parse.parser import parse_protocol
from plateflow.parse.segment import segment
from plateflow.parse.value_maps import value_map_off

_STEPS = ("Pipetting:\n - 100 µL substrate into rows A-H, cols 1-4\n"
          " - 100 µL enzyme into cols 1-3\n - read A405 every 30 s for 10 min\n\n")


@pytest.mark.parametrize("heading", [
    "Results (slopes 0-5 min, mOD/min, mean of 3):",
    "Data analysis (slopes 1-6 min, r2 > 0.99):",
    "Calculations (blank = col 12, n = 3):",
])
def test_a_no_step_heading_with_numbers_in_its_remark_is_a_heading(heading: str) -> None:
    text = _STEPS + heading + "\n A 41.2 | B 39.8 | C 36.1\n-> fit gives 0.5 mM, 200 µL total\n"
    names = [name for _, name in segment(text).headings]
    assert heading.rstrip(":") in names
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "dispense", "read"]


@pytest.mark.parametrize("note", [
    "1st run: lag ~1 min in all wells, trashed.",
    "Signal plateau after 8 min in all wells.",
    "Rates went flat after 6 min at the top concentrations.",
])
def test_a_time_seen_in_the_data_is_no_wait(note: str) -> None:
    text = _STEPS + note + "\n"
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "dispense", "read"]


@pytest.mark.parametrize(("clause", "kept"), [
    ("100 µL of 2x pNPP into rows A-H, cols 1-4: row A = 20 mM, row H = 0 mM",
     "100 µL of 2x pNPP into rows A-H, cols 1-4."),
    ("Add 50 µL standard to column 1: A1 = 1000 pg/mL, B1 = 500 pg/mL",
     "Add 50 µL standard to column 1."),
    ("Add 100 µL of the serum dilutions to rows B-G: B = 1:100, C = 1:200",
     "Add 100 µL of the serum dilutions to rows B-G."),
])
def test_a_colon_remark_mapping_rows_to_values_comes_off(clause: str, kept: str) -> None:
    assert value_map_off(clause) == kept


@pytest.mark.parametrize("clause", [
    "Reservoir 1 = Diluent; Reservoir 2 = Conjugate",
    "Plate map: A1 = blank, B1 = S1",
    "Note: 1 OD = 50 µg/mL",
])
def test_a_map_without_a_step_before_it_stays(clause: str) -> None:
    assert value_map_off(clause) == clause


def test_a_step_with_a_row_value_map_reads_its_own_wells() -> None:
    text = ("Pipetting:\n - 100 µL of substrate into rows A-H, cols 1-4: row A = 20 mM ... "
            "row G = 0.3 mM,\n   row H = 0 mM (buffer only)\n - 100 µL of enzyme into cols 1-3\n")
    steps = parse_protocol(text).instrument
    assert [s.op for s in steps] == ["dispense", "dispense"]
    assert len(steps[0].target) == 32


@pytest.mark.parametrize(("first", "second", "wells"), [
    ("100 µL ALP (0.5 U/mL) -> A1-C10 with 8-ch, fast, col 1 -> 10",
     "100 µL buffer -> A11-C12 instead of enzyme", (30, 6)),
    ("50 µL sample into columns 1-10, in duplicate", "50 µL PBS into column 12 (blank)",
     (80, 8)),
    ("20 µL stop → A1-H6, same order", "20 µL water → A7-H7 (no-stop ctrl)", (48, 8)),
])
def test_two_aimed_volumes_on_two_lines_of_one_item_are_two_steps(
        first: str, second: str, wells: tuple[int, int]) -> None:
    text = f"Plate:\n - {first}\n   {second}\n - read A405\n"
    steps = parse_protocol(text).instrument
    assert [s.op for s in steps] == ["dispense", "dispense", "read"]
    assert (len(steps[0].target), len(steps[1].target)) == wells
