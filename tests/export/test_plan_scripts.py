"""What the exported plans ask of the robot: hygienic washes, saved reads, one digest.

These read the scripts as text (no robot simulator): tests/export/test_replay.py runs
the same scripts on opentrons.simulate and PyLabRobot.
"""

from __future__ import annotations

import re

import pytest
from full_plate import ROWS, full_plate_layout

from plateflow.export import build_export
from plateflow.export.plan import prepare
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate.summary import format_summary


def full_plate_elisa(repeats: int = 4, volume: float = 100) -> tuple[StructuredProtocol,
                                                                     PlateLayout]:
    wash = {"op": "wash", "repeats": repeats, "volume_ul": 300}
    protocol = StructuredProtocol.model_validate({"kit_title": "Full plate ELISA",
                                                  "instrument": [
        {"op": "dispense", "reagent": "sample", "from_layout": True, "volume_ul": volume},
        {"op": "incubate", "duration_s": 7200, "temperature_c": 37, "shake_rpm": 500}, wash,
        {"op": "dispense", "reagent": "detection antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 3600, "temperature_c": 22}, wash,
        {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 900},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 450}]})
    return protocol, full_plate_layout()


@pytest.fixture(scope="module")
def ot2():
    return build_export(*full_plate_elisa(), "opentrons-ot2")


def test_the_ot2_full_plate_elisa_meets_the_walk_away_targets(ot2):
    simulation = ot2.plan.simulation
    assert simulation.longest_empty_s <= 5 * 60
    # Every stop counts: pauses and plate moves by hand (the plate stays on the shaker).
    assert len(ot2.lowered.pauses) + len(ot2.lowered.hand_moves) <= 3
    durations = ot2.plan.platform.durations_s
    pipetting = sum(durations.get(c.op, 0.0) for c in ot2.plan.sequence.commands
                    if c.op in {"ASPIRATE", "DISPENSE", "MIX", "INSTALL", "EJECT"})
    assert pipetting <= 1.5 * 3600  # within 1.5x of an hour of hand-written pipetting
    # The 22 °C incubation stays on the deck: no temperature module is loaded for it.
    assert "set_temperature(22" not in ot2.script


def test_wash_fills_go_in_from_the_top_and_the_wash_tips_are_parked(ot2):
    script = ot2.script
    fills = re.findall(r"dispense\(300, plate\[['\"][A-H]\d+['\"]\](\.top\(\))?\)", script)
    assert fills and all(top == ".top()" for top in fills)
    assert "return_tip()" in script
    # A parked set is picked up again at the spots it was returned to.
    picks = re.findall(r"(\w+)\.pick_up_tip\((\w+)\[(['\"]\w+['\"])\]\)", script)
    assert len(picks) > len(set(picks))


def test_the_flex_saves_its_reads_and_uses_api_2_23():
    result = build_export(*full_plate_elisa(), "opentrons-flex")
    assert re.search(r"\"apiLevel\": ['\"]2\.23['\"]", result.script)
    assert re.search(r"\.read\(export_filename=['\"]full_plate_elisa_step10['\"]\)",
                     result.script)


def test_pylabrobot_parks_tips_and_dispenses_wash_at_the_rim():
    script = build_export(*full_plate_elisa(), "pylabrobot-starlet").script
    assert "await lh.return_tips(" in script
    assert "liquid_height=tops(" in script


def test_one_digest_names_the_plan_in_the_summary_and_the_scripts(ot2):
    digest = ot2.plan.sequence.digest()
    assert re.fullmatch(r"[0-9a-f]{12}", digest)
    assert f"Plan digest: {digest}" in ot2.script
    assert f"Plan digest: {digest}" in format_summary(ot2.plan.simulation, ot2.plan.sequence)
    again = prepare(*full_plate_elisa(), "opentrons-ot2")
    assert again.sequence.digest() == digest
    other = prepare(*full_plate_elisa(volume=90), "opentrons-ot2")
    assert other.sequence.digest() != digest


def _covered() -> tuple[StructuredProtocol, PlateLayout]:
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}1", role=WellRole.SAMPLE, sample="s")
                                for r in ROWS])
    protocol = StructuredProtocol.model_validate({"kit_title": "covered", "instrument": [
        {"op": "dispense", "reagent": "antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 3600, "covered": True},
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100}]})
    return protocol, layout


def test_the_flex_gripper_puts_the_lid_on_and_takes_it_off():
    result = build_export(*_covered(), "opentrons-flex")
    script = result.script
    assert re.search(r"load_lid_stack\(['\"]corning_96_wellplate_360ul_lid['\"]", script)
    on = re.search(r"move_lid\(['\"]C4['\"], plate, use_gripper=True\)", script)
    off = re.search(r"move_lid\(plate, ['\"]C4['\"], use_gripper=True\)", script)
    assert on and off and on.start() < off.start()
    assert not any("lid" in p.lower() for p in result.lowered.pauses)
    # The OT-2 has no gripper: the user does it at a pause.
    ot2 = build_export(*_covered(), "opentrons-ot2")
    assert "move_lid" not in ot2.script
    assert any("lid" in p.lower() for p in ot2.lowered.pauses)


def test_a_module_is_pre_heated_at_the_start_of_the_run(ot2):
    # The OT-2 plate lives on its heater-shaker: heating it at the start would warm the
    # wells while the samples go in, so it heats at its step (after pipetting started).
    script = ot2.script
    assert "set_target_temperature(37)" not in script
    assert script.index(".pick_up_tip(") < script.index("set_and_wait_for_temperature(37)")
    flex = build_export(*_warm_on_the_temperature_module(), "opentrons-flex").script
    assert flex.index("start_set_temperature(30)") < flex.index(".pick_up_tip(")
    assert flex.index(".pick_up_tip(") < flex.index(".set_temperature(30)")


def _warm_on_the_temperature_module() -> tuple[StructuredProtocol, PlateLayout]:
    protocol, layout = _covered()
    protocol.instrument[1].temperature_c = 30
    return protocol, layout
