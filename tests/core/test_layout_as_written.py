"""Layouts as people write them: units, dilutions and named control levels in the cells.

A writer who never saw plateflow puts what they mean in the columns: "1000 pg/mL", "100
ng/mL EGF", "1:100" for a serum's dilution, "NC" as a negative control's level.
"""

from __future__ import annotations

import json

import pytest

from plateflow.compile import compile_protocol
from plateflow.compile.reservoirs import loading_order
from plateflow.errors import LayoutError
from plateflow.export.plan import prepare
from plateflow.export.report import load_lines
from plateflow.loop.outputs import bom_text
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.layout_io import layout_to_csv, parse_layout_csv
from plateflow.model.protocol import DispenseStep, StructuredProtocol
from plateflow.simulate import simulate

HEADER = "well,role,level,concentration,sample,replicate\n"


def one(row: str) -> WellAssignment:
    return parse_layout_csv(HEADER + row + "\n").wells[0]


@pytest.mark.parametrize("cell, value, unit", [
    ("1000 pg/mL", 1000, "pg/mL"), ("0 nM", 0, "nM"), ("10 uM", 10, "uM"),
    ("10 µM", 10, "µM"), ("0 mg/dL", 0, "mg/dL"), ("2.5 ug", 2.5, "ug"),
    ("50 U/mL", 50, "U/mL"), ("5 µg/mL", 5, "µg/mL"), ("5 ug/ml", 5, "ug/ml"),
    ("5 μg/mL", 5, "μg/mL"), ("7.5ng/mL", 7.5, "ng/mL"), ("1e3 pg / mL", 1000, "pg/mL"),
    ("10 units/mL", 10, "units/mL"), ("2 IU/mL", 2, "IU/mL"), ("0.1 %", 0.1, "%"),
    ("2 ug/well", 2, "ug/well"), ("0 µg / well", 0, "µg/well"),
    ("500 cells/well", 500, "cells/well"),
])
def test_a_concentration_keeps_its_unit(cell: str, value: float, unit: str):
    item = one(f"A1,standard,1,{cell},,1")
    assert (item.concentration, item.unit, item.analyte, item.dilution) == (value, unit, None,
                                                                            None)


def test_words_after_the_unit_are_the_analyte_and_shown_with_it():
    item = one("A1,sample,1,100 ng/mL EGF,phospho-ERK,1")
    assert (item.concentration, item.unit, item.analyte) == (100, "ng/mL", "EGF")
    assert item.concentration_text() == "100 ng/mL EGF"
    # the sample names the liquid; its concentration (with what it is of) tells it from the
    # same sample at another one
    assert item.liquid() == "sample phospho-ERK 100 ng/mL EGF"


@pytest.mark.parametrize("cell, why", [
    ("10 s", "time"), ("100 uL", "length"), ("5 frogs/mL", "not a unit"),
    ("1:0.5", "1 or more"), ("mouse", "not a number"), ("1:2:3", "not a number"),
])
def test_what_is_no_concentration_is_refused_in_one_line_naming_it(cell: str, why: str):
    with pytest.raises(LayoutError) as info:
        parse_layout_csv(HEADER + "A1,blank,,,,1\n" + f"A2,standard,1,{cell},,1\n")
    message = str(info.value)
    assert message.startswith("line 3: concentration") and why in message
    assert "\n" not in message


@pytest.mark.parametrize("cell", ["1:100", "1/100", "100x", "100 X", "x100", "1 : 100"])
def test_a_dilution_is_the_wells_dilution_factor(cell: str):
    item = one(f"A1,sample,,{cell},mouse1,1")
    assert (item.dilution, item.concentration) == (100, None)
    assert item.liquid() == "sample mouse1 1:100"


def test_each_dilution_of_a_sample_is_its_own_liquid_and_replicates_share_one():
    layout = parse_layout_csv(HEADER + "\n".join([
        "A1,sample,1,1:100,mouse1,1", "A2,sample,2,1:200,mouse1,1", "B1,sample,1,1:100,mouse1,2",
        "A3,sample,,1:100,mouse2,1", "A4,control,,1:100,,1", "A5,sample,,,mouse1,1"]) + "\n")
    liquids = {item.well: item.liquid() for item in layout.wells}
    assert liquids == {"A1": "sample mouse1 1:100", "A2": "sample mouse1 1:200",
                       "B1": "sample mouse1 1:100", "A3": "sample mouse2 1:100",
                       "A4": "control 1:100", "A5": "sample mouse1"}
    # Loaded as a person prepares them: by sample, lowest dilution first.
    assert loading_order(layout) == ["sample mouse1", "sample mouse1 1:100",
                                     "sample mouse1 1:200", "sample mouse2 1:100",
                                     "control 1:100"]


@pytest.mark.parametrize("rows, liquids", [
    (["A1,sample,,2 uM,staurosporine,1", "A2,sample,,0.67 uM,staurosporine,1",
      "B1,sample,,2 uM,staurosporine,2"],
     {"A1": "sample staurosporine 2 uM", "A2": "sample staurosporine 0.67 uM",
      "B1": "sample staurosporine 2 uM"}),
    (["A1,control,,10 ng/mL,EGF,1", "A2,control,,1 ng/mL,EGF,1"],
     {"A1": "control EGF 10 ng/mL", "A2": "control EGF 1 ng/mL"}),
    (["A1,sample,,100,drug X,1", "A2,sample,,10,drug X,1"],
     {"A1": "sample drug X 100", "A2": "sample drug X 10"}),
])
def test_a_sample_at_each_concentration_is_its_own_liquid(rows, liquids):
    """A compound's dose series: each concentration is a tube of its own, replicates share it."""
    layout = parse_layout_csv(HEADER + "\n".join(rows) + "\n")
    assert {item.well: item.liquid() for item in layout.wells} == liquids


def test_a_dilution_column_reads_too_and_two_dilutions_of_one_well_are_refused():
    text = "well,role,concentration,sample,dilution\nA1,sample,10 uM,cmpd,1:10\nA2,sample,,s,50\n"
    first, second = parse_layout_csv(text).wells
    assert (first.concentration, first.unit, first.dilution) == (10, "uM", 10)
    assert second.dilution == 50
    with pytest.raises(LayoutError, match="line 2: a dilution in both"):
        parse_layout_csv("well,role,concentration,sample,dilution\nA1,sample,1:5,s,1:10\n")


@pytest.mark.parametrize("level, sample, name, label", [
    ("NC", "", "NC", None), ("LPC", "LPC pool", "LPC pool", "LPC"), ("HPC", "HPC", "HPC", None),
])
def test_a_named_level_of_a_control_is_its_name_or_a_label(level, sample, name, label):
    item = one(f"A1,control,{level},,{sample},1")
    assert (item.level, item.sample, item.label) == (None, name, label)
    assert item.liquid() == f"control {name}"


def test_a_calibrants_level_must_stay_a_number():
    with pytest.raises(LayoutError, match=r"line 2: level 'NC' of a calibrant must be a number"):
        one("A1,standard,NC,100,,1")


def test_the_csv_and_json_of_such_a_layout_read_back_the_same():
    layout = parse_layout_csv(HEADER + "\n".join([
        "A1,standard,1,1000 pg/mL,TNF,1", "A2,sample,,1:10,amostra1,1",
        "A3,control,NC,,NC pool,1", "A4,sample,1,100 ng/mL EGF,ERK,1"]) + "\n")
    again = parse_layout_csv(layout_to_csv(layout))
    assert again.wells == layout.wells
    assert PlateLayout.model_validate_json(layout.model_dump_json()).wells == layout.wells


def test_a_layout_without_the_new_fields_dumps_as_before():
    data = json.loads(WellAssignment(well="A1", role=WellRole.CALIBRANT, level=1,
                                     concentration=500).model_dump_json())
    assert set(data) == {"well", "role", "level", "concentration", "sample", "replicate",
                         "group", "start", "start_volume_ul"}
    assert "dilution" in json.loads(WellAssignment(well="A1", role=WellRole.SAMPLE,
                                                   dilution=10).model_dump_json())
    plain = parse_layout_csv(HEADER + "A1,standard,1,500,,1\n")
    assert layout_to_csv(plain) == HEADER + "A1,calibrant,1,500,,1\n"


def test_a_json_layout_with_a_unit_of_the_wrong_kind_is_refused():
    with pytest.raises(ValueError, match="not a concentration"):
        WellAssignment(well="A1", role=WellRole.CALIBRANT, concentration=1, unit="min")


def _rack_layout() -> PlateLayout:
    return parse_layout_csv(HEADER + "\n".join([
        "A1,standard,1,1 ng/mL,,1", "A2,standard,2,500 pg/mL,,1", "A3,standard,3,250 pg/mL,,1",
        "A4,blank,,,,1", "B1,sample,,1:100,mouse1,1", "B2,sample,,1:100,mouse1,2",
        "B3,sample,,1:200,mouse1,1", "C1,sample,,1:100,mouse2,1", "D1,control,NC,,,1"]) + "\n")


def _samples() -> StructuredProtocol:
    return StructuredProtocol(instrument=[DispenseStep(
        reagent="standards and samples", volume_ul=100, from_layout=True, target="sample_like")])


def test_the_bill_of_materials_has_a_tube_for_each_dilution_and_names_the_units(bioforge):
    layout = _rack_layout()
    sequence = compile_protocol(_samples(), layout, bioforge)
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection
    held = list(sequence.reservoirs.values())
    assert held == ["calibrant 1", "calibrant 2", "calibrant 3", "blank", "sample mouse1 1:100",
                    "sample mouse1 1:200", "sample mouse2 1:100", "control NC"]
    text = bom_text(result, "abc", layout)
    assert "calibrant 1 (1 ng/mL)" in text and "calibrant 2 (500 pg/mL)" in text
    row = next(line for line in text.splitlines() if "sample mouse1 1:100" in line)
    assert row.split()[-3:] == ["220", "200", "20"]  # two wells of it: one tube, 200 µL drawn


def test_the_ot2_tubes_hold_each_dilution_highest_standard_first():
    plan = prepare(_samples(), _rack_layout(), "opentrons-ot2")
    lines = load_lines(plan, {})
    assert lines[0].startswith("tube rack A A1: ") and "calibrant 1 (1 ng/mL)" in lines[0]
    tubes = [line.split(": ")[1] for line in lines if line.startswith("tube rack")]
    assert [t for t in tubes if "mouse" in t] == [
        "250 µL sample mouse1 1:100 (position 18)", "150 µL sample mouse1 1:200 (position 19)",
        "150 µL sample mouse2 1:100 (position 20)"]


@pytest.mark.parametrize("cell, level", [
    ("S1", 1), ("Std 2", 2), ("STD-3", 3), ("C4", 4), ("cal5", 5), ("level 6", 6), ("S0", 0)])
def test_a_calibrants_level_may_carry_its_letters(cell: str, level: int):
    assert one(f"A1,standard,{cell},100,,1").level == level


def test_a_calibrants_level_that_names_no_number_is_still_refused():
    with pytest.raises(LayoutError, match="must be a number"):
        one("A1,standard,top,100,,1")
