"""Named well groups in a plate layout (NSB, B0, QC1 ...): the model, CSV and JSON."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st
from pydantic import ValidationError

from plateflow.errors import LayoutError
from plateflow.model.layout import PlateLayout, WellAssignment, check_group_name
from plateflow.model.layout_io import layout_to_csv, parse_layout_csv, parse_layout_json

CSV = ("well,role,level,sample,group\n"
       "A1,blank,,,NSB\nA2,blank,,,NSB\n"
       "B1,calibrant,1,,B0\nB2,calibrant,1,,B0\n"
       "C1,control,,QC1,QC low\nC2,sample,,S1,\n")


def test_groups_are_read_from_csv_in_plate_order_and_selected_by_name():
    layout = parse_layout_csv(CSV)
    assert layout.groups() == {"NSB": ["A1", "A2"], "B0": ["B1", "B2"], "QC low": ["C1"]}
    assert layout.select("B0") == ["B1", "B2"]
    assert layout.select("nsb") == ["A1", "A2"]  # a text writes "the nsb wells"
    assert layout.group("qc LOW") == ["C1"]
    assert layout.group("QC2") is None
    assert layout.select("standards") == ["B1", "B2"]  # roles keep their own groups


def test_an_unknown_group_names_the_layouts_groups():
    with pytest.raises(LayoutError, match="unknown well group 'QC2'.*NSB, B0, QC low"):
        parse_layout_csv(CSV).select("QC2")


def test_csv_and_json_round_trip_keep_the_groups():
    layout = parse_layout_csv(CSV)
    again = parse_layout_csv(layout_to_csv(layout))
    assert again.groups() == layout.groups()
    assert parse_layout_json(layout.model_dump_json()).groups() == layout.groups()


def test_a_layout_without_groups_writes_the_csv_it_always_wrote():
    text = layout_to_csv(parse_layout_csv("well,role\nA1,blank\nA2,sample\n"))
    assert text.splitlines()[0] == "well,role,level,concentration,sample,replicate"


@pytest.mark.parametrize("name, reason", [
    ("standards", "already names the wells of a role"),
    ("Blanks", "already names the wells of a role"),
    ("   ", "needs a name"),
    ("x" * 41, "longer than 40"),
    ("NSB\nB0", "line break"),
])
def test_names_a_group_cannot_take(name, reason):
    with pytest.raises(ValueError, match=reason):
        check_group_name(name)


def test_a_bad_group_in_a_csv_names_its_line_and_well():
    with pytest.raises(LayoutError, match=r"line 3 \(well A2\): group: 'samples' already"):
        parse_layout_csv("well,role,group\nA1,blank,NSB\nA2,sample,samples\n")
    with pytest.raises(LayoutError, match=r"line 2 \(well A1\): well A1 is empty but named"):
        parse_layout_csv("well,role,group\nA1,empty,NSB\n")


def test_an_empty_well_cannot_be_in_a_group():
    with pytest.raises(ValidationError, match="an empty well receives nothing"):
        WellAssignment(well="A1", role="empty", group="NSB")


@given(st.text(min_size=1, max_size=40).filter(
    lambda s: s.strip() and s.isprintable() and s.strip().lower() not in
    ("all", "sample_like", "standards", "samples", "blanks", "controls")))
def test_any_printable_name_survives_csv_and_json(name):
    layout = PlateLayout(wells=[WellAssignment(well="D4", role="sample", sample="S1", group=name)])
    assert parse_layout_csv(layout_to_csv(layout)).groups() == {name.strip(): ["D4"]}
    assert parse_layout_json(layout.model_dump_json()).groups() == {name.strip(): ["D4"]}
