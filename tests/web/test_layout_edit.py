"""The layout editor's rules: replicate groups, numbering, presets (plateflow.web.layout_edit)."""

from __future__ import annotations

from collections import defaultdict

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.errors import LayoutError
from plateflow.model.layout import PlateFormat, PlateLayout, WellRole
from plateflow.model.layout_io import layout_to_csv, parse_layout_csv
from plateflow.web.layout_edit import (
    Assignment,
    Preset,
    assign,
    name_group,
    preset_layout,
    split_groups,
)

PLATE = PlateFormat(size=96)


def rect(r0: int, r1: int, c0: int, c1: int) -> list[str]:
    rows = PLATE.row_names()
    return [f"{rows[r]}{c}" for r in range(r0, r1 + 1) for c in range(c0, c1 + 1)]


def test_duplicates_across_pair_neighbours_in_a_row():
    groups = split_groups(PLATE, rect(0, 1, 1, 4), 2, "across")
    assert groups == [["A1", "A2"], ["A3", "A4"], ["B1", "B2"], ["B3", "B4"]]


def test_triplicates_down_stack_in_a_column_and_keep_a_short_remainder():
    groups = split_groups(PLATE, rect(0, 3, 1, 1), 3, "down")
    assert groups == [["A1", "B1", "C1"], ["D1"]]


def test_calibrant_ladder_levels_concentrations_and_replicates():
    layout = assign(PlateLayout(), rect(0, 2, 1, 2), Assignment(
        role=WellRole.CALIBRANT, replicates=2, concentration=1000, dilution=2))
    by_well = {w.well: w for w in layout.wells}
    assert [by_well[w].level for w in ("A1", "A2", "B1", "C2")] == [1, 1, 2, 3]
    assert [by_well[w].concentration for w in ("A1", "B1", "C1")] == [1000, 500, 250]
    assert [by_well[w].replicate for w in ("A1", "A2", "B1", "B2")] == [1, 2, 1, 2]


def test_next_assignment_continues_levels_and_sample_numbers():
    layout = assign(PlateLayout(), ["A1", "A2"], Assignment(role=WellRole.CALIBRANT, replicates=2))
    layout = assign(layout, ["B1", "B2"], Assignment(role=WellRole.CALIBRANT, replicates=2))
    layout = assign(layout, ["A3", "A4"], Assignment(role=WellRole.SAMPLE))
    layout = assign(layout, ["A5"], Assignment(role=WellRole.SAMPLE))
    by_well = {w.well: w for w in layout.wells}
    assert by_well["B1"].level == 2
    assert [by_well[w].sample for w in ("A3", "A4", "A5")] == ["S1", "S2", "S3"]


def test_empty_removes_wells_and_renumbers_what_is_left():
    layout = assign(PlateLayout(), rect(0, 0, 1, 3), Assignment(role=WellRole.BLANK))
    layout = assign(layout, ["A1"], Assignment(role=WellRole.EMPTY))
    assert layout.used_wells() == ["A2", "A3"]
    assert sorted(w.replicate for w in layout.wells) == [1, 2]


def test_nothing_selected_and_off_plate_wells_are_clear_errors():
    with pytest.raises(LayoutError, match="no wells selected"):
        assign(PlateLayout(), [], Assignment(role=WellRole.BLANK))
    with pytest.raises(LayoutError, match="I1"):
        assign(PlateLayout(), ["I1"], Assignment(role=WellRole.BLANK))


def test_preset_puts_standards_in_columns_1_2_and_samples_after():
    layout = preset_layout(Preset(levels=7, blank=True, top_concentration=400))
    by_well = {w.well: w for w in layout.wells}
    assert {w for w in layout.wells_with_role(WellRole.CALIBRANT)} == set(rect(0, 6, 1, 2))
    assert layout.wells_with_role(WellRole.BLANK) == ["H1", "H2"]
    assert by_well["G2"].level == 7 and by_well["G2"].concentration == 400 / 2**6
    assert by_well["A3"].sample == by_well["A4"].sample == "S1"
    assert by_well["H12"].sample == "S40"


def test_preset_refuses_more_samples_than_fit():
    with pytest.raises(LayoutError, match="do not fit"):
        preset_layout(Preset(samples=41))
    with pytest.raises(LayoutError, match="rows"):
        preset_layout(Preset(levels=8, blank=True))


selections = st.tuples(
    st.integers(0, 7), st.integers(0, 7), st.integers(1, 12), st.integers(1, 12)
).map(lambda t: rect(min(t[0], t[1]), max(t[0], t[1]), min(t[2], t[3]), max(t[2], t[3])))
roles = st.sampled_from([WellRole.BLANK, WellRole.CALIBRANT, WellRole.SAMPLE, WellRole.CONTROL])


@settings(max_examples=40, deadline=None)
@given(edits=st.lists(st.tuples(selections, roles, st.integers(1, 3),
                                st.sampled_from(["across", "down"])), min_size=1, max_size=4))
def test_every_liquid_has_replicates_numbered_one_to_n(edits):
    layout = PlateLayout()
    for wells, role, replicates, direction in edits:
        layout = assign(layout, wells, Assignment(role=role, replicates=replicates,
                                                  direction=direction))
    numbers: dict[str, list[int]] = defaultdict(list)
    for item in layout.wells:
        numbers[item.liquid()].append(item.replicate)
    for liquid, found in numbers.items():
        assert sorted(found) == list(range(1, len(found) + 1)), liquid


@settings(max_examples=40, deadline=None)
@given(wells=selections, role=roles, replicates=st.integers(1, 3),
       direction=st.sampled_from(["across", "down"]))
def test_groups_partition_the_selection_and_each_group_is_one_liquid(
        wells, role, replicates, direction):
    groups = split_groups(PLATE, wells, replicates, direction)
    flat = [w for g in groups for w in g]
    assert sorted(flat) == sorted(wells) and len(flat) == len(set(flat))
    assert all(1 <= len(g) <= replicates for g in groups)
    layout = assign(PlateLayout(), wells, Assignment(role=role, replicates=replicates,
                                                     direction=direction))
    liquid = {w.well: w.liquid() for w in layout.wells}
    for group in groups:
        assert len({liquid[w] for w in group}) == 1
    if role in (WellRole.CALIBRANT, WellRole.SAMPLE, WellRole.CONTROL):
        assert len({liquid[g[0]] for g in groups}) == len(groups)


@settings(max_examples=25, deadline=None)
@given(edits=st.lists(st.tuples(selections, roles), min_size=1, max_size=3))
def test_edited_layouts_survive_the_csv_format(edits):
    layout = PlateLayout()
    for wells, role in edits:
        layout = assign(layout, wells, Assignment(role=role, replicates=2, concentration=50))
    again = parse_layout_csv(layout_to_csv(layout), size=96)
    assert {w.well: w for w in again.wells} == {w.well: w for w in layout.wells}


# --- named well groups ----------------------------------------------------------------

def _ladder() -> PlateLayout:
    return preset_layout(Preset(levels=7, samples=4))


def test_naming_wells_puts_them_in_a_group_and_moves_them_from_another():
    layout = name_group(_ladder(), ["H1", "H2"], "NSB")
    assert layout.groups() == {"NSB": ["H1", "H2"]}
    layout = name_group(layout, ["H2", "A1"], " B0 ")
    assert layout.groups() == {"B0": ["A1", "H2"], "NSB": ["H1"]}
    assert name_group(layout, ["A1", "H2"], "").groups() == {"NSB": ["H1"]}  # ungroup


def test_a_new_role_keeps_the_group_and_emptying_a_well_drops_it():
    layout = name_group(_ladder(), ["A3", "A4"], "QC1")
    relabelled = assign(layout, ["A3", "A4"], Assignment(role=WellRole.CONTROL, prefix="QC"))
    assert relabelled.groups() == {"QC1": ["A3", "A4"]}
    assert relabelled.get("A3").role is WellRole.CONTROL
    assert assign(layout, ["A3"], Assignment(role=WellRole.EMPTY)).groups() == {"QC1": ["A4"]}


@pytest.mark.parametrize("wells, name, message", [
    (["G12"], "NSB", "G12 hold nothing yet: assign them a role"),
    ([], "NSB", "no wells selected"),
    (["A1"], "samples", "already names the wells of a role"),
    (["A1"], "a\tb", "a tab"),
])
def test_what_cannot_be_named_says_why(wells, name, message):
    with pytest.raises(LayoutError, match=message):
        name_group(_ladder(), wells, name)


def test_naming_leaves_the_given_layout_unchanged():
    layout = _ladder()
    name_group(layout, ["A1"], "NSB")
    assert layout.groups() == {}


def test_new_standards_take_the_unit_the_layouts_standards_are_written_in():
    layout = parse_layout_csv("well,role,level,concentration\nA1,standard,1,1000 pg/mL\n"
                              "A2,sample,,\n")
    changed = assign(layout, ["B1", "C1"], Assignment(role=WellRole.CALIBRANT, replicates=1,
                                                      concentration=500, dilution=2))
    by_well = {item.well: item for item in changed.wells}
    assert [(by_well[w].concentration, by_well[w].unit) for w in ("B1", "C1")] == [
        (500, "pg/mL"), (250, "pg/mL")]
    # A layout of bare numbers stays one.
    plain = assign(parse_layout_csv("well,role\nA2,sample\n"), ["B1"],
                   Assignment(role=WellRole.CALIBRANT, replicates=1, concentration=500))
    assert [item.unit for item in plain.wells if item.well == "B1"] == [None]
