"""The compiler resolves a WellSelection against the layout: groups, role fallbacks,
exclusions; a name the layout lacks is refused naming the step, the phrase and the fix."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from plateflow.compile import compile_protocol
from plateflow.compile.group_targets import resolve_selection
from plateflow.errors import CompileError, LayoutError
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole, default_layout
from plateflow.model.layout_io import parse_layout_csv
from plateflow.model.protocol import DispenseStep, ReadStep, StructuredProtocol, WellSelection
from plateflow.simulate import simulate

CSV = ("well,role,level,sample,group\n"
       "A1,calibrant,1,,\nA2,calibrant,2,,\n"
       "B1,control,,,B0\nB2,control,,,B0\n"
       "C1,blank,,,NSB\nC2,blank,,,NSB\n"
       "D1,sample,,S1,\nD2,sample,,S2,\n")
NSB = WellSelection(include=["NSB"], fallback={"NSB": ["blanks"]}, phrase="the NSB wells")
B0 = {"B0": ["controls", "blanks"]}


def _reached(selection: WellSelection, layout: PlateLayout, bioforge) -> set[str]:
    protocol = StructuredProtocol(instrument=[
        DispenseStep(reagent="buffer", volume_ul=50, target=selection),
        ReadStep(wavelength_nm=450)])
    result = simulate(compile_protocol(protocol, layout, bioforge), bioforge)
    assert result.ok, result.rejection
    return {w for w, ledger in result.wells.items() if ledger.contents.get("buffer")}


def test_a_named_group_reaches_only_its_wells(bioforge):
    assert _reached(NSB, parse_layout_csv(CSV), bioforge) == {"C1", "C2"}


def test_every_well_except_a_group(bioforge):
    everything_but = WellSelection(exclude=["NSB"], fallback={"NSB": ["blanks"]})
    assert _reached(everything_but, parse_layout_csv(CSV), bioforge) == {
        "A1", "A2", "B1", "B2", "D1", "D2"}


def test_roles_and_groups_together_in_plate_order():
    chosen = WellSelection(include=["standards", "B0", "samples"], fallback=B0)
    assert resolve_selection(parse_layout_csv(CSV), chosen) == [
        "A1", "A2", "B1", "B2", "D1", "D2"]


def test_without_the_group_column_the_word_falls_back_to_its_roles():
    layout = parse_layout_csv(CSV.replace(",NSB", ",").replace(",B0", ","))
    assert resolve_selection(layout, NSB) == ["C1", "C2"]
    # a sandwich kit's zero standard is its blank, when there is no control either
    no_controls = PlateLayout(wells=[WellAssignment(well="A1", role=WellRole.CALIBRANT),
                                     WellAssignment(well="H1", role=WellRole.BLANK)])
    assert resolve_selection(no_controls, WellSelection(include=["B0"], fallback=B0)) == ["H1"]


def test_the_older_sample_column_name_still_names_a_subgroup():
    layout = PlateLayout(wells=[WellAssignment(well="A1", role=WellRole.SAMPLE),
                                WellAssignment(well="D1", role=WellRole.CONTROL, sample="NSB")])
    assert resolve_selection(layout, NSB) == ["D1"]


@pytest.mark.parametrize("selection, name", [
    (WellSelection(include=["TA"], phrase="the total activity wells"), "TA"),
    (WellSelection(include=["standards", "NSB"], fallback={"NSB": ["blanks"]},
                   phrase="the standard and NSB wells"), "NSB"),
    (WellSelection(exclude=["QC9"], phrase="every well except the QC9 wells"), "QC9"),
])
def test_a_name_the_layout_lacks_is_refused_with_the_step_phrase_and_fix(selection, name,
                                                                         bioforge):
    layout = PlateLayout(wells=[WellAssignment(well="A1", role=WellRole.CALIBRANT),
                                WellAssignment(well="A2", role=WellRole.SAMPLE)])
    protocol = StructuredProtocol(instrument=[
        DispenseStep(reagent="buffer", volume_ul=50, target=selection)])
    with pytest.raises(CompileError) as info:
        compile_protocol(protocol, layout, bioforge)
    text = str(info.value)
    assert info.value.step == 0 and text.startswith("step 1 (dispense)")
    assert selection.phrase in text and f"add a group column with {name}" in text
    assert "\n" not in text


def test_an_excluded_role_with_no_well_excludes_nothing():
    layout = PlateLayout(wells=[WellAssignment(well="A1", role=WellRole.SAMPLE)])
    assert resolve_selection(layout, WellSelection(exclude=["blanks"])) == ["A1"]


def test_the_default_layout_applies_a_group_to_all_wells_as_an_assumption(bioforge):
    protocol = StructuredProtocol(instrument=[
        DispenseStep(reagent="buffer", volume_ul=50, target=NSB)])
    sequence = compile_protocol(protocol, default_layout(), bioforge)
    (assumed,) = sequence.assumptions
    assert "the NSB wells applied to all wells" in assumed.message


ROLES = st.sampled_from([WellRole.BLANK, WellRole.CALIBRANT, WellRole.SAMPLE,
                         WellRole.CONTROL])


@given(st.lists(st.tuples(ROLES, st.sampled_from([None, "NSB", "B0", "QC1"])),
                min_size=1, max_size=12),
       st.lists(st.sampled_from(["NSB", "B0", "QC1", "blanks", "samples"]), max_size=3))
def test_an_exclusion_never_returns_a_left_out_well(cells, left_out):
    wells = [WellAssignment(well=f"A{i + 1}", role=role, group=group)
             for i, (role, group) in enumerate(cells)]
    layout = PlateLayout(wells=wells)
    selection = WellSelection(exclude=left_out)
    try:
        chosen = resolve_selection(layout, selection)
    except LayoutError as exc:
        assert any(name not in ("blanks", "samples") and layout.group(name) is None
                   for name in left_out), exc
        return
    for name in left_out:
        assert not set(chosen) & set(resolve_selection(layout, WellSelection(include=[name]))
                                     if layout.select(name) or layout.group(name) else [])
    assert set(chosen) <= set(layout.used_wells())
