"""Plate layouts: CSV/JSON in and out, errors that name the line or well, the grid."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.errors import LayoutError
from plateflow.model.layout import (
    PlateFormat,
    PlateLayout,
    WellAssignment,
    WellRole,
    default_layout,
    row_name,
)
from plateflow.model.layout_io import (
    layout_to_csv,
    parse_layout_csv,
    parse_layout_json,
    read_layout,
    render_grid,
    write_layout,
)


def test_plate_formats():
    assert [(PlateFormat(size=s).rows, PlateFormat(size=s).columns) for s in (96, 384, 1536)] \
        == [(8, 12), (16, 24), (32, 48)]
    assert row_name(25) == "Z" and row_name(26) == "AA" and row_name(31) == "AF"
    plate = PlateFormat(size=1536)
    assert plate.position("AF48") == (31, 47) and plate.normalize("af048") == "AF48"
    assert PlateFormat().normalize(" b07 ") == "B7"


@pytest.mark.parametrize(("size", "well", "words"), [
    (96, "A13", "unknown well A13 on a 96-well plate (A1 to H12)"),
    (96, "I1", "unknown well I1"),
    (96, "A0", "unknown well A0"),
    (1536, "BA1", "not a well name"),
    (96, "1A", "not a well name"),
])
def test_bad_well_names(size, well, words):
    with pytest.raises(LayoutError, match=words.replace("(", r"\(").replace(")", r"\)")):
        PlateFormat(size=size).position(well)


def test_csv_reads_roles_levels_and_samples():
    layout = parse_layout_csv(
        "well,role,level,concentration,sample,replicate\n"
        "A1,blank,,,,1\nB1,standard,1,1000,,1\nB2,STD,2,500,,\nA3,sample,,,S1,2\n"
        "H12,ctrl,,,QC-high,\n")
    assert layout.plate.size == 96
    assert [(w.well, w.role) for w in layout.wells][:2] == [
        ("A1", WellRole.BLANK), ("B1", WellRole.CALIBRANT)]
    assert layout.get("B2").liquid() == "calibrant 2"
    assert layout.get("A3").liquid() == "sample S1" and layout.get("A3").replicate == 2
    assert layout.get("H12").liquid() == "control QC-high"
    assert layout.select("standards") == ["B1", "B2"]
    assert layout.select("all") == ["A1", "A3", "B1", "B2", "H12"]


@pytest.mark.parametrize("written, role, group", [
    ("NSB", WellRole.BLANK, "NSB"), ("nsb", WellRole.BLANK, "NSB"),
    ("B0", WellRole.CONTROL, "B0"), ("TA", WellRole.CONTROL, "TA"),
])
def test_a_competitive_kits_well_kinds_are_roles_with_their_group(written, role, group):
    layout = parse_layout_csv(f"well,role,group\nA1,{written},\nA2,{written},own\n")
    first, second = layout.wells
    assert first.role is role and first.group == group
    assert second.role is role and second.group == "own"  # a written group wins


def test_only_well_and_role_are_required_and_a_bigger_plate_is_declared():
    layout = parse_layout_csv("# plate: 384\nrole,well\nsample,P24\n")
    assert layout.plate.size == 384 and layout.wells[0].well == "P24"
    assert parse_layout_csv("role,well\nsample,P24\n", size=384).plate.size == 384
    with pytest.raises(LayoutError, match="line 2: unknown well P24 on a 96-well plate"):
        parse_layout_csv("role,well\nsample,P24\n")


@pytest.mark.parametrize(("text", "words"), [
    ("", "the layout is empty"),
    ("well,kind\nA1,sample\n", "line 1: the header must name at least 'well' and 'role'"),
    ("well,role,colour\nA1,sample,red\n", "line 1: unknown column(s) colour"),
    ("well,role\nA1,sample\nA01,blank\n", "line 3: duplicate well A1 (first on line 2)"),
    ("well,role\nA1,sample\nA2,solvent\n", "line 3: unknown role 'solvent'"),
    ("well,role,level\nA1,calibrant,1.5\n", "line 2: level '1.5' must be a whole number"),
    ("well,role,concentration\nA1,calibrant,lots\n", "line 2: concentration 'lots' is not"),
    ("well,role,concentration\nA1,calibrant,-3\n", "line 2 (well A1): concentration"),
    ("well,role\nA1,sample,extra\n", "line 2: 3 cells but the header has 2"),
    ("well,role\n,sample\n", "line 2: the well cell is empty"),
])
def test_csv_errors_name_the_line(text, words):
    with pytest.raises(LayoutError) as info:
        parse_layout_csv(text)
    assert words in str(info.value)


def test_unknown_well_on_a_given_plate_size_names_the_line():
    with pytest.raises(LayoutError, match="line 3: unknown well A13 on a 96-well plate"):
        parse_layout_csv("well,role\nA1,sample\nA13,sample\n", size=96)


def test_csv_and_json_round_trip(tmp_path):
    layout = PlateLayout(plate=PlateFormat(size=384), name="mine", wells=[
        WellAssignment(well="A1", role=WellRole.BLANK, replicate=1),
        WellAssignment(well="B2", role=WellRole.CALIBRANT, level=3, concentration=12.5),
        WellAssignment(well="P24", role=WellRole.SAMPLE, sample="S 9"),
    ])
    for name in ("l.csv", "l.json"):
        path = tmp_path / name
        write_layout(layout, path)
        back = read_layout(path, size=384)
        assert back.wells == layout.wells and back.plate == layout.plate
    assert parse_layout_csv(layout_to_csv(layout)).wells == layout.wells


def test_json_errors_name_the_entry(tmp_path):
    with pytest.raises(LayoutError, match="line 1"):
        parse_layout_json("{oops")
    with pytest.raises(LayoutError, match="layout entry 2: unknown well Z1"):
        parse_layout_json('{"wells": [{"well": "A1", "role": "sample"}, '
                          '{"well": "Z1", "role": "sample"}]}')
    with pytest.raises(LayoutError, match="duplicate well A1"):
        parse_layout_json('{"wells": [{"well": "A1", "role": "sample"}, '
                          '{"well": "a1", "role": "blank"}]}')
    with pytest.raises(LayoutError, match="does not exist"):
        read_layout(tmp_path / "none.csv")


def test_default_layout_is_the_whole_plate_as_one_sample():
    layout = default_layout(384)
    assert len(layout.used_wells()) == 384
    assert {w.liquid() for w in layout.wells} == {"sample"}


def test_grid_rendering():
    layout = parse_layout_csv("well,role,level,sample\nA1,blank,,\nB1,calibrant,2,\n"
                              "C3,sample,,S1\nH12,control,,\n")
    grid = render_grid(layout).splitlines()
    assert grid[0].split() == [str(c) for c in range(1, 13)]
    assert grid[1].split()[:2] == ["A", "B"]
    assert grid[2].split()[:2] == ["B", "C2"]
    assert grid[3].split()[3] == "S1"
    assert grid[8].split()[-1] == "Q"
    assert "calibrant" in grid[-1]


@settings(max_examples=30, deadline=None)
@given(size=st.sampled_from([96, 384, 1536]), data=st.data())
def test_any_well_name_normalizes_and_round_trips(size, data):
    plate = PlateFormat(size=size)
    well = data.draw(st.sampled_from(plate.wells()))
    row, column = plate.position(well)
    assert plate.wells()[row * plate.columns + column] == well
    assert plate.normalize(well.lower()) == well
