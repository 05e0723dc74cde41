"""The exported scripts on simulators nobody here wrote, and the three ledgers compared.

Every bundled example runs through ``opentrons.simulate`` as an OT-2 and as a Flex
protocol and through PyLabRobot's simulating backend with tip and volume tracking
on; the per-well ledgers rebuilt from their logs and trackers must equal plateflow's.
The tampering tests show the cross-check is not a formality: change one volume or one
well in a script and the ledgers disagree, drop one tip pick-up and the robot software
refuses the script.
"""

from __future__ import annotations

import re

import pytest

from plateflow.errors import SimulationError
from plateflow.export import EXPORT_PLATFORMS, build_export, compare_ledgers, export_protocol
from plateflow.export import opentrons as ot
from plateflow.export import pylabrobot as plr
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole, default_layout
from plateflow.model.protocol import StructuredProtocol

pytestmark = pytest.mark.robots


def protocol(*steps: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "replay test",
                                              "instrument": list(steps)})


@pytest.mark.parametrize("platform_id", EXPORT_PLATFORMS)
def test_every_bundled_example_runs_on_the_robot_simulators_and_the_ledgers_agree(
        example, platform_id):
    result = build_export(example.protocol, example.layout, platform_id, verify=True)
    replay = result.replay
    assert replay is not None and replay.log_lines > 0
    assert replay.differences == []
    # The robot's ledger covers the same wells with the same final contents.
    assert set(replay.ledger) == set(result.plan.simulation.wells)


def _full_plate_elisa() -> tuple[StructuredProtocol, PlateLayout]:
    wells = []
    for i, row in enumerate("ABCDEFGH"):
        wells += [WellAssignment(well=f"{row}{c}", role=WellRole.CALIBRANT, level=i + 1)
                  for c in (1, 2)]
    for column in range(3, 13):
        wells += [WellAssignment(well=f"{row}{column}", role=WellRole.SAMPLE,
                                 sample=f"S{(column - 3) * 4 + i // 2 + 1}")
                  for i, row in enumerate("ABCDEFGH")]
    wash = {"op": "wash", "repeats": 3, "volume_ul": 300}
    steps = protocol(
        {"op": "dispense", "reagent": "sample", "from_layout": True, "volume_ul": 100},
        {"op": "incubate", "duration_s": 7200, "temperature_c": 37, "shake_rpm": 500}, wash,
        {"op": "dispense", "reagent": "detection antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 3600}, wash,
        {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 450, "reference_nm": [650]})
    return steps, PlateLayout(wells=wells, name="full plate")


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "pylabrobot-starlet"])
def test_a_full_plate_elisa_with_8_channel_columns_agrees_on_all_96_wells(platform_id):
    steps, layout = _full_plate_elisa()
    result = build_export(steps, layout, platform_id, verify=True)
    assert result.replay.differences == []
    assert len(result.replay.ledger) == 96
    a1 = result.replay.ledger["A1"]
    assert a1.added("calibrant 1") == pytest.approx(100)
    assert a1.final_volume_ul == pytest.approx(150)


def test_a_serial_dilution_with_mixing_agrees_through_every_mixture():
    columns = range(1, 7)
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="x") for c in columns for r in "ABCDEFGH"])
    sources = [f"{r}{c}" for c in range(1, 6) for r in "ABCDEFGH"]
    targets = [f"{r}{c + 1}" for c in range(1, 6) for r in "ABCDEFGH"]
    steps = protocol(
        {"op": "dispense", "reagent": "diluent", "volume_ul": 100},
        {"op": "dispense", "reagent": "top standard", "volume_ul": 100,
         "target": [f"{r}1" for r in "ABCDEFGH"]},
        {"op": "transfer", "volume_ul": 100, "sources": sources, "targets": targets,
         "mix_cycles": 3})
    for platform_id in EXPORT_PLATFORMS:
        result = build_export(steps, layout, platform_id, verify=True)
        assert result.replay.differences == [], platform_id
        # Each column halves the standard, and gives half of itself on: the last
        # column keeps 100/2**5 µL of it, the first half of its 100 µL.
        ledger = result.replay.ledger
        assert ledger["A6"].contents["top standard"] == pytest.approx(100 / 2 ** 5)
        assert ledger["H1"].contents["top standard"] == pytest.approx(50)


def test_four_hundred_microlitres_in_trips_passes_opentrons_and_agrees(deepwell_ot2):
    result = build_export(protocol({"op": "dispense", "reagent": "buffer", "volume_ul": 400}),
                          default_layout(), deepwell_ot2, verify=True)
    assert result.replay.differences == []
    assert result.replay.ledger["A1"].final_volume_ul == pytest.approx(400)


def test_export_protocol_with_verify_writes_a_script_opentrons_accepts(tmp_path):
    steps, layout = _fig5_like()
    out = export_protocol(steps, layout, "opentrons-flex", tmp_path / "elisa.py", verify=True)
    assert out.read_text().startswith('"""')
    assert ot.simulate_script(out.read_text())


# --- the cross-check can fail ------------------------------------------------------------

def _fig5_like() -> tuple[StructuredProtocol, PlateLayout]:
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="x") for c in (1, 2) for r in "ABCDEFGH"])
    return protocol({"op": "dispense", "reagent": "buffer", "volume_ul": 100},
                    {"op": "wash", "repeats": 2, "volume_ul": 200},
                    {"op": "dispense", "reagent": "substrate", "volume_ul": 50}), layout


def test_a_changed_volume_in_an_opentrons_script_is_caught_by_the_ledger_comparison():
    steps, layout = _fig5_like()
    result = build_export(steps, layout, "opentrons-ot2")
    # (from above: the substrate goes into washed wells, which keep a film of the buffer)
    tampered, count = re.subn(r"dispense\(50, (plate\['A2'\](?:\.top\(\))?)\)",
                              r"dispense(40, \1)", result.script, count=1)
    assert count == 1
    ledger = ot.ledger_from_events(ot.simulate_script(tampered), result.plan)
    problems = compare_ledgers(result.plan.simulation.wells, ledger, name="opentrons")
    # The 8-channel pipette at A2 serves column 2: exactly those wells differ.
    assert problems and all(re.match(r"well [A-H]2\b", p) for p in problems)
    assert "well A2: final volume 50 µL in plateflow, 40 µL in opentrons" in problems


def test_a_missing_tip_pick_up_makes_opentrons_refuse_the_script():
    steps, layout = _fig5_like()
    script = build_export(steps, layout, "opentrons-flex").script
    tampered = re.sub(r"\n\s+\w+\.pick_up_tip\([^\n]*", "", script, count=1)
    assert tampered != script
    with pytest.raises(SimulationError, match="opentrons.simulate rejects.*[Tt]ip"):
        ot.simulate_script(tampered)


def test_a_dispense_into_another_well_in_a_pylabrobot_script_is_caught():
    steps, layout = _fig5_like()
    result = build_export(steps, layout, "pylabrobot-starlet")
    column_2 = ", ".join(f"'{r}2'" for r in "ABCDEFGH") + "), vols=[50]"
    column_3 = column_2.replace("2'", "3'")
    assert result.script.count(column_2) == 1  # the substrate goes to column 2 once
    ledger, _ = plr.replay(result.script.replace(column_2, column_3), result.plan)
    problems = compare_ledgers(result.plan.simulation.wells, ledger, name="PyLabRobot",
                               limit=50)
    assert "well A3: only in the PyLabRobot ledger" in problems
    assert any(p.startswith("well A2: final volume 50 µL in plateflow, 0 µL") for p in problems)


def test_pylabrobot_refuses_dispensing_more_than_the_tip_holds():
    steps, layout = _fig5_like()
    result = build_export(steps, layout, "pylabrobot-starlet")
    column_2 = ", ".join(f"'{r}2'" for r in "ABCDEFGH") + "), vols=[50]"
    tampered = result.script.replace(column_2, column_2.replace("[50]", "[80]"))
    assert tampered != result.script
    with pytest.raises(SimulationError, match="PyLabRobot rejects.*TooLittleLiquid"):
        plr.replay(tampered, result.plan)


def test_a_refilled_reagent_column_still_agrees_on_every_well():
    result = build_export(protocol({"op": "wash", "volume_ul": 300},  # position 1 is the wash
                                   {"op": "dispense", "reagent": "substrate", "volume_ul": 200}),
                          default_layout(), "opentrons-flex", verify=True)
    assert result.lowered.pauses and result.replay.differences == []
