"""Liquid-handling settings from data: kinds of liquid by their names, and what each needs."""

from __future__ import annotations

import re

import pytest

from plateflow.export import build_export
from plateflow.export.handling import EMPTYING, handling_table
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol


@pytest.mark.parametrize(("name", "kind"), [
    ("Wash Buffer (1x)", "wash"), ("PBST", "wash"), ("washing solution", "wash"),
    ("50% glycerol stock", "viscous"), ("diluted human serum", "viscous"),
    ("EDTA plasma", "viscous"),
    ("lysis buffer", "foaming"), ("1% SDS in water", "foaming"),
    ("Triton X-100 solution", "foaming"),
    ("TMB substrate", "aqueous"), ("stop solution", "aqueous"), ("Sample", "aqueous"),
])
def test_a_liquid_kind_comes_from_words_in_its_name(name, kind):
    assert handling_table().kind_of(name) == kind


def test_every_kind_has_settings_and_emptying_is_slow_and_low():
    table = handling_table()
    for entry in table.kinds:
        assert table.of(entry.kind) is table.settings[entry.kind]
    emptying = table.of(EMPTYING)
    assert emptying.aspirate_rate < 1 and emptying.aspirate_height_mm < table.of(
        "aqueous").aspirate_height_mm


def _protocol() -> tuple[StructuredProtocol, PlateLayout]:
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample="s")
                                for c in (1, 2) for r in "ABCDEFGH"])
    protocol = StructuredProtocol.model_validate({"kit_title": "handling", "instrument": [
        {"op": "dispense", "reagent": "glycerol blocking mix", "volume_ul": 100},
        {"op": "wash", "repeats": 2, "volume_ul": 250, "reagent": "PBST"},
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100}]})
    return protocol, layout


def test_the_opentrons_script_sets_rates_heights_and_blow_outs_per_kind():
    script = build_export(*_protocol(), "opentrons-ot2").script
    assert re.search(r"flow_rate\.aspirate = default_rates\[.+\]\[0\] \* 0\.3  # viscous",
                     script)
    assert re.search(r"flow_rate\.aspirate = default_rates\[.+\]\[0\] \* 0\.5  # emptying",
                     script)
    assert re.search(r"\.aspirate\(\d+, plate\[.+\]\.bottom\(0\.5\)\)", script)
    fill = re.search(r"\.dispense\(250, plate\[.+\]\.top\(\)\)\n\s+(\w+)\.blow_out\(\)", script)
    assert fill is not None
    # Back to the defaults for the plain substrate.
    assert re.search(r"flow_rate\.aspirate = default_rates\[.+\]\[0\] \* 1  # aqueous", script)


def test_the_pylabrobot_script_sets_rates_and_liquid_heights():
    script = build_export(*_protocol(), "pylabrobot-starlet").script
    assert "flow_rates=[30] *" in script  # viscous: 0.3 x 100 µL/s
    assert re.search(r"await lh\.aspirate\(at\(lw\['plate'\].+liquid_height=\[0\.5\] \* \d",
                     script)


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
def test_the_settings_run_on_the_robot_simulators_with_agreeing_ledgers(platform_id):
    result = build_export(*_protocol(), platform_id, verify=True)
    assert result.replay is not None and result.replay.differences == []


def _small_top_dispense(volume_ul: float) -> str:
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}1", role=WellRole.SAMPLE, sample="s")
                                for r in "ABCDEFGH"])
    protocol = StructuredProtocol.model_validate({"kit_title": "small", "instrument": [
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": volume_ul}]})
    return build_export(protocol, layout, "opentrons-ot2").script


@pytest.mark.parametrize("volume_ul", [2, 5, 10])
def test_a_small_dispense_from_the_top_touches_the_tip_on_the_well_wall(volume_ul):
    # a drop of a few µL hangs on the tip above the liquid: the wall must take it
    script = _small_top_dispense(volume_ul)
    touched = re.search(rf"\.dispense\({volume_ul}, (plate\[[^]]+\])\.top\(\)\)\n\s+\w+"
                        rf"\.touch_tip\(\1, v_offset=-1\)", script)
    assert touched is not None
    assert handling_table().hanging_drop(300) == 10


@pytest.mark.parametrize("volume_ul", [11, 50])
def test_a_larger_dispense_falls_off_the_tip_without_a_touch(volume_ul):
    assert "touch_tip" not in _small_top_dispense(volume_ul)


def test_pylabrobot_has_no_touch_so_a_small_drop_goes_in_contact_with_fresh_tips():
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="s") for c in (1, 2) for r in "ABCDEFGH"])
    protocol = StructuredProtocol.model_validate({"kit_title": "small", "instrument": [
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 3}]})
    script = build_export(protocol, layout, "pylabrobot-starlet").script
    small = script[script.index("Step 2"):]
    dispenses = re.findall(r"await lh\.dispense\(.*vols=\[3\].*", small)
    # at the bottom, in the substrate (not from the well's top)
    assert len(dispenses) == 2 and all("liquid_height=[0.5] * 8" in d for d in dispenses)
    assert handling_table().contact_bottom_mm == 0.5
    # a fresh set of tips for each column: none goes back to the stop solution
    assert small.count("pick_up_tips") == small.count("discard_tips") == 2


@pytest.mark.parametrize(("volume_ul", "contact"), [(1, True), (4, True), (10, True),
                                                 (11, False), (60, False)])
def test_a_small_dispense_into_dry_wells_goes_to_the_bottom(volume_ul, contact):
    # into dry wells the tip goes in (no touch): a drop of a few µL must meet the bottom,
    # lower than Opentrons' default 1 mm clearance leaves a 1 µL drop hanging
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}1", role=WellRole.SAMPLE, sample="s")
                                for r in "ABCDEFGH"])
    protocol = StructuredProtocol.model_validate({"kit_title": "dry", "instrument": [
        {"op": "dispense", "reagent": "inhibitor", "volume_ul": volume_ul}]})
    script = build_export(protocol, layout, "opentrons-ot2").script
    [line] = re.findall(rf".*\.dispense\({volume_ul}, plate\[.*", script)
    assert line.endswith(".bottom(0.5))") == contact and "top()" not in line
    assert "touch_tip" not in script


@pytest.mark.robots
def test_the_touch_runs_on_the_opentrons_simulator_with_an_agreeing_ledger():
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}1", role=WellRole.SAMPLE, sample="s")
                                for r in "ABCDEFGH"])
    protocol = StructuredProtocol.model_validate({"kit_title": "small", "instrument": [
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 5}]})
    result = build_export(protocol, layout, "opentrons-ot2", verify=True)
    assert "touch_tip" in result.script
    assert result.replay is not None and result.replay.differences == []


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
def test_contact_and_touched_off_drops_run_on_the_robot_simulators(platform_id):
    # 1 µL into dry wells (in contact, at the bottom), then 3 µL onto 50 µL (touched off
    # where the head can, else in contact with fresh tips): the ledgers agree
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="s") for c in (1, 2) for r in "ABCDEFGH"])
    protocol = StructuredProtocol.model_validate({"kit_title": "drops", "instrument": [
        {"op": "dispense", "reagent": "inhibitor", "volume_ul": 1},
        {"op": "dispense", "reagent": "assay buffer", "volume_ul": 50},
        {"op": "dispense", "reagent": "ATP", "volume_ul": 3}]})
    result = build_export(protocol, layout, platform_id, verify=True)
    assert result.replay is not None and result.replay.differences == []
    script = result.script
    if platform_id == "pylabrobot-starlet":  # both small steps at the bottom, no touch
        assert script.count("liquid_height=[0.5] * 8") == 4 and "touch_tip" not in script
    else:  # the dry step at the bottom, the other touched off (a column at a time)
        assert script.count(".bottom(0.5))") == script.count("touch_tip(") == 2
