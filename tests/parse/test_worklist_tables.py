"""A LIMS worklist or spreadsheet export (issue 13): capitalised field names that carry the
unit ("VOL_UL", "SHAKE_RPM"), an ACTION column with the verb and a REAGENT column with the
liquid, a step table after a preparation checklist, and a plate status that dates the
seeding ("SEEDED 2026-01-12").
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.header_units import header_units, with_units
from plateflow.parse.plate_start import read_start


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("header, unit", [
    ("VOL_UL", "µL"),
    ("Volume (µL)", "µL"),
    ("time [min]", "min"),
    ("SHAKE_RPM", "rpm"),
    ("Temp C", "°C"),
    ("Duration (s)", "s"),
])
def test_a_header_ending_in_a_unit_gives_it(header: str, unit: str) -> None:
    assert header_units(["Action", header]) == {1: unit}


@pytest.mark.parametrize("header", ["REAGENT", "TIME", "Notes", "Wells", "VERIFIED_BY"])
def test_a_header_without_a_unit_gives_none(header: str) -> None:
    assert header_units([header]) == {}


def test_only_bare_numbers_take_the_unit() -> None:
    units = {1: "µL", 2: "min"}
    assert with_units(["ADD", "25", "15 MIN"], units) == ["ADD", "25 µL", "15 MIN"]
    assert with_units(["ADD", "10-20", ""], units) == ["ADD", "10-20 µL", ""]


WORKLIST = """\
RUN SHEET EXPORT
PLATE_STATE: PLATED 2025-06-02 (8000 cells/well in 50 uL, done)

PREPARATION:
 [ ] warm the assay buffer to RT
 [ ] thaw the substrate on ice

SEQ | OPERATION | LIQUID         | VOLUME_UL | DURATION | TEMPERATURE | SHAKE_RPM
--- | --------- | -------------- | --------- | -------- | ----------- | ---------
1   | ASPIRATE  | MEDIUM         |           |          |             |
2   | DISPENSE  | ASSAY BUFFER   | 30        |          |             |
3   | INCUBATE  |                |           | 20 MIN   | 37 C        | 300
4   | DISPENSE  | SUBSTRATE      | 15        |          |             |
5   | SHAKE     |                |           | 30 S     |             | 800
6   | READ      | FLUORESCENCE   |           |          |             |
"""


def test_a_worklist_after_its_preparation_checklist_is_the_run() -> None:
    ops = _ops(WORKLIST)
    assert [s["op"] for s in ops] == ["remove", "dispense", "incubate", "dispense", "shake",
                                      "read"]
    assert ops[1]["reagent"].lower() == "assay buffer" and ops[1]["volume_ul"] == 30
    assert ops[2]["duration_s"] == 1200 and ops[2]["temperature_c"] == 37
    assert ops[2]["shake_rpm"] == 300
    assert ops[3]["reagent"].lower() == "substrate" and ops[3]["volume_ul"] == 15
    assert ops[4]["duration_s"] == 30 and ops[4]["speed_rpm"] == 800
    assert ops[5]["mode"] == "fluorescence"


MIXED_CASE = """\
Plate work

| Step | Action | Reagent | Volume (µL) | Time (min) |
|---|---|---|---|---|
| 1 | Add | blocking buffer | 200 | 60 |
| 2 | Wash | PBS-T | 300 | |
| 3 | Add | TMB | 100 | 15 |
"""


def test_an_action_column_and_a_reagent_column_make_one_step() -> None:
    ops = _ops(MIXED_CASE)
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "incubate"]
    assert ops[0]["reagent"] == "blocking buffer" and ops[0]["volume_ul"] == 200
    assert ops[1]["duration_s"] == 3600
    assert ops[2]["reagent"] == "PBS-T" and ops[2]["volume_ul"] == 300
    assert ops[3]["reagent"] == "TMB" and ops[4]["duration_s"] == 900


@pytest.mark.parametrize("text, how", [
    ("PLATE_STATUS: SEEDED 2026-01-12 (10 000 cells/well in 100 uL, done)", "seeded"),
    ("Cells plated on 12/01/2026 in 80 µL medium in a 96-well plate", "seeded"),
    ("Plate coated 2026-01-11 with capture antibody", "coated"),
])
def test_a_dated_seeding_or_coating_is_the_plates_start(text: str, how: str) -> None:
    start = read_start(text)
    assert start is not None and start.how == how


def test_a_count_of_cells_is_no_cell_name() -> None:
    start = read_start("PLATE_STATUS: SEEDED 2026-01-12 (20 000 cells/well in 100 uL)")
    assert start is not None and start.on == "cells"
