"""Reagents kept cold or dark and dark incubations, as the robot scripts say them."""

from __future__ import annotations

import pytest

from plateflow.export.lowering import lower
from plateflow.export.plan import prepare
from plateflow.export.report import deck_lines, load_lines
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol


def plan_for(platform: str, dark_conjugate: bool = False):
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 1800, "dark": dark_conjugate},
        {"op": "wash", "repeats": 2, "volume_ul": 250},
        {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 900, "dark": True},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 450}]})
    layout = PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE, sample="pool")
                                for w in ("A1", "B1", "C1")])
    return prepare(protocol, layout, platform)


@pytest.mark.parametrize("platform", ["opentrons-ot2", "opentrons-flex", "pylabrobot-starlet"])
def test_the_substrate_is_loaded_at_a_pause_that_names_its_place_and_volume(platform):
    plan = plan_for(platform)
    lowered, levels = lower(plan)
    loads = [p for p in lowered.pauses if p.startswith("Load TMB substrate into ")]
    assert len(loads) == 1
    position = next(p for p, liquid in plan.sequence.reservoirs.items()
                    if liquid == "TMB substrate")
    labware, well = plan.backend.position(position)
    label = plan.backend.labware[labware].label or labware
    assert f"{label} {well} (position {position}: " in loads[0]
    assert "light-sensitive" in loads[0]
    line = next(x for x in load_lines(plan, levels) if "TMB substrate" in x)
    assert "load it at the pause before its step" in line


def test_without_a_gripper_the_dark_incubation_asks_for_an_opaque_cover():
    lowered, _ = lower(plan_for("opentrons-ot2", dark_conjugate=True))
    covers = [p for p in lowered.pauses if "opaque lid or aluminium foil" in p]
    assert len(covers) == 1  # the conjugate's, not the timed TMB development's


@pytest.mark.parametrize("platform", ["opentrons-ot2", "pylabrobot-starlet"])
def test_no_pause_inside_a_timed_development_without_a_gripper(platform):
    """TMB develops 15 min until the stop: a cover and an uncover by hand would stretch it."""
    plan = plan_for(platform)
    steps = [c.step for c in plan.sequence.commands if c.op == "PAUSE"]
    assert not [s for s in steps if s in (3, 4)]  # none after the TMB addition, before the stop
    lowered, _ = lower(plan)
    assert not any("opaque lid" in p for p in lowered.pauses)
    assumed = [a.message for a in plan.sequence.assumptions if a.parameter == "covered"]
    assert any("develops uncovered" in text for text in assumed)


def test_with_a_gripper_the_lid_is_listed_as_opaque():
    plan = plan_for("opentrons-flex")
    lowered, _ = lower(plan)
    assert lowered.lid_moves
    assert not any("opaque lid or aluminium foil" in p for p in lowered.pauses)
    assert any("opaque (black) lid, since step 5 incubates in the dark" in x
               for x in deck_lines(plan, lowered))


def test_the_bench_read_is_one_trip_counted_once_in_the_header():
    from plateflow.export.report import plan_lines

    plan = plan_for("opentrons-ot2")
    lowered, _ = lower(plan)
    # Lid, plate off, read: the robot does nothing between them, one stop; the run ends
    # there, so the plate is not carried back to an idle robot.
    trip = [p for p in lowered.pauses if "Read the plate on your plate reader" in p]
    assert len(trip) == 1
    assert trip[0].index("Take the plate off the robot") < trip[0].index("Read the plate")
    assert "Put the plate back" not in trip[0] and trip[0] == lowered.pauses[-1]
    assert not lowered.hand_moves  # the plate ends where it was: no move in the script
    line = plan_lines(plan, lowered)[-1]
    total = len(lowered.pauses) + len(lowered.hand_moves)
    assert line.startswith(f"The run pauses {total} time(s) for the user (")
    assert "read at 1 of them" in line and "plate move" in line


def test_a_heated_incubation_left_open_is_said_in_the_ot2_script_header():
    # the engineer who runs the script decides whether to cover the plate by hand
    from plateflow.export import build_export
    from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
    from plateflow.model.protocol import StructuredProtocol
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}1", role=WellRole.SAMPLE,
                                               sample="s") for r in "ABCDEFGH"])
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 3600, "temperature_c": 37, "shake_rpm": 400},
        {"op": "read", "wavelength_nm": 450}]})
    header = build_export(protocol, layout, "opentrons-ot2").script.split('"""')[1]
    assert "stays uncovered for 60 min at 37 °C" in header  # on the Heater-Shaker: no move
    flex = build_export(protocol, layout, "opentrons-flex").script.split('"""')[1]
    assert "stays uncovered" not in flex
    # unshaken, the plate goes onto the temperature module by hand: the lid goes on there
    protocol.instrument[1].shake_rpm = None
    moved = build_export(protocol, layout, "opentrons-ot2")
    assert "stays uncovered" not in moved.script
    assert any(m.startswith("Put the lid on the plate. Then: Move the plate to:")
               for m in moved.lowered.hand_moves)
    assert not any(p.startswith("Put the lid") for p in moved.lowered.pauses)


@pytest.mark.robots
def test_the_flex_gripper_lids_a_heated_incubation_and_opentrons_runs_it():
    from plateflow.export import build_export
    from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
    from plateflow.model.protocol import StructuredProtocol
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="s") for r in "ABCDEFGH" for c in (1, 2)])
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 5400, "temperature_c": 37},
        {"op": "dispense", "reagent": "substrate", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 450}]})
    result = build_export(protocol, layout, "opentrons-flex", verify=True)
    assert result.script.count("protocol.move_lid(") == 2  # on before, off after
    assert result.replay is not None and result.replay.differences == []
