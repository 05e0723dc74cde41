"""Partial tip pickup in the exports: the 8-channel pipette of the Flex, the OT-2 (on its
deck of low labware behind every 8-channel target) and PyLabRobot's STARlet takes short
columns with fewer nozzles; the OT-2's p20 multi says why it does not."""

from __future__ import annotations

import re

import pytest

from plateflow.export import build_export
from plateflow.export.heads import refused_note, with_pipettes
from plateflow.export.plan import load_export_platform
from plateflow.export.tips import TipCursor, plan_racks
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol


def _short_columns() -> tuple[StructuredProtocol, PlateLayout]:
    """Rows A-E in two columns, A-C in two more (the shape of a small ELISA layout)."""
    rows = {1: "ABCDE", 2: "ABCDE", 3: "ABC", 4: "ABC"}
    wells = [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample=f"S{c}{r}")
             for c, letters in rows.items() for r in letters]
    protocol = StructuredProtocol.model_validate({"kit_title": "Short columns", "instrument": [
        {"op": "dispense", "reagent": "coating buffer", "volume_ul": 100},
        {"op": "incubate", "duration_s": 600},
        {"op": "remove"},
        {"op": "dispense", "reagent": "substrate", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 450}]})
    return protocol, PlateLayout(wells=wells, name="short columns")


@pytest.fixture(scope="module")
def flex():
    return build_export(*_short_columns(), "opentrons-flex")


def test_the_flex_configures_a_partial_column_from_the_front_nozzle(flex):
    script = flex.script
    layouts = re.findall(r"flex_8channel_1000\.configure_nozzle_layout\(style=protocol_api\."
                         r"PARTIAL_COLUMN, start='H1', end='([A-H])1'\)", script)
    assert set(layouts) == {"D", "F"}  # 5 and 3 nozzles
    # its tips come from the rack in C3 (partial pickups from A1 would leave the deck)
    rack = re.search(r"(\w+) = protocol\.load_labware\('opentrons_flex_96_tiprack_1000ul', "
                     r"'C3'", script)
    assert rack is not None
    picks = re.findall(rf"flex_8channel_1000\.pick_up_tip\({rack.group(1)}\['([A-H])(\d+)'\]\)",
                       script)
    # the last column's back rows first, the H1 nozzle at the front one of them: the idle
    # nozzles hang behind the rack, then over the spots emptied (Opentrons' own tip order)
    assert picks[:2] == [("E", "12"), ("H", "12")]


def test_a_partial_group_is_addressed_by_its_front_well(flex):
    # a 5-nozzle dispense into rows A-E of column 1 names E1 (under the H1 nozzle)
    assert re.search(r"flex_8channel_1000\.dispense\(\d+(\.\d+)?, plate\['E1'\]", flex.script)
    assert not re.search(r"flex_8channel_1000\.dispense\([^)]*plate\['A1'\]", flex.script)


def _seven_well_columns() -> tuple[StructuredProtocol, PlateLayout]:
    """Rows A-G of six columns (a layout that keeps row H for blanks it does not use)."""
    wells = [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample=f"S{c}")
             for c in range(1, 7) for r in "ABCDEFG"]
    protocol = StructuredProtocol.model_validate({"kit_title": "Seven-well columns",
                                                  "instrument": [
        {"op": "dispense", "reagent": "blocking buffer", "volume_ul": 150},
        {"op": "incubate", "duration_s": 900},
        {"op": "wash", "volume_ul": 200, "repeats": 2},
        {"op": "dispense", "reagent": "dye", "volume_ul": 60},
        {"op": "read", "wavelength_nm": 490}]})
    return protocol, PlateLayout(wells=wells, name="seven-well columns")


@pytest.fixture(scope="module")
def ot2():
    return build_export(*_short_columns(), "opentrons-ot2")


def test_the_ot2_configures_partial_columns_from_the_front_nozzle(ot2):
    layouts = re.findall(r"p300_multi_gen2\.configure_nozzle_layout\(style=protocol_api\."
                         r"PARTIAL_COLUMN, start='H1', end='([A-H])1'\)", ot2.script)
    assert set(layouts) == {"D", "F"}
    assert not any("are pipetted well by well" in w for w in ot2.warnings)
    assert any(w.startswith("partial tip pickup") and "racks in 9" in w for w in ot2.warnings)


def test_the_ot2_multi_takes_tips_only_from_the_rack_in_slot_9(ot2):
    # the rack in 2 stands right of the Heater-Shaker (in 1), where Opentrons refuses an
    # 8-channel pipette; the trash behind 9 leaves the idle nozzles room
    racks = dict(re.findall(r"(tips_\d+) = protocol\.load_labware\('opentrons_96_tiprack_300ul'"
                            r", '(\d+)'\)", ot2.script))
    multi = re.search(r"load_instrument\('p300_multi_gen2', 'left', tip_racks=\[([^\]]*)\]",
                      ot2.script)
    assert multi is not None
    assert [racks[name.strip()] for name in multi.group(1).split(",")] == ["9"]


def test_the_multi_never_gets_a_rack_beside_the_heater_shaker_even_alone():
    # the single pipette needs no tips: the multi would otherwise take both racks
    plan = plan_racks({"p300_multi_gen2": (8, 20)}, ["9", "2"], "opentrons-ot2",
                      partial={"p300_multi_gen2": [0]}, multichannel=[0])
    assert plan.racks == {"p300_multi_gen2": [0]}
    plan = plan_racks({"p300_single_gen2": (1, 5), "p300_multi_gen2": (8, 20)}, ["2", "9"],
                      "opentrons-ot2", multichannel=[1])
    assert plan.racks == {"p300_multi_gen2": [1], "p300_single_gen2": [0]}


def test_the_p20_multi_keeps_whole_columns_and_says_why():
    platform = load_export_platform("opentrons-ot2")
    assert platform.backend is not None
    pair = next(s for s in platform.backend.pipette_sets if s.label.startswith("p20 GEN2"))
    head = with_pipettes(platform, pair).handlers.liquid_handler.widest_head()
    assert head.partial_min is None and "p20 multi" in head.partial_refused
    _, layout = _short_columns()
    note = refused_note(with_pipettes(platform, pair), layout)
    assert note and "well by well" in note[0] and "slot 3 before 6" in note[0]


def test_the_pylabrobot_script_uses_channel_subsets_and_drops_only_those():
    script = build_export(*_short_columns(), "pylabrobot-starlet").script
    assert re.search(r"pick_up_tips\(spots\([^)]*'A\d+', 'B\d+', 'C\d+', 'D\d+', 'E\d+'\), "
                     r"use_channels=\[0, 1, 2, 3, 4\]\)", script)
    assert "discard_tips(use_channels=[0, 1, 2, 3, 4])" in script


def test_the_tip_cursor_keeps_partial_columns_away_from_full_pickups():
    cursor = TipCursor(channels=8, racks=[0, 1], partial_racks=[1])
    assert cursor.take(3) == (1, ("A12", "B12", "C12"))  # back rows first
    assert cursor.take(5) == (1, ("D12", "E12", "F12", "G12", "H12"))  # the rows left
    assert cursor.take(3) == (1, ("A11", "B11", "C11"))  # no room: the column before
    assert cursor.take() == (0, tuple(f"{r}1" for r in "ABCDEFGH"))
    for _ in range(11):
        cursor.take()  # rack 0 full
    rack, spots = cursor.take()
    assert rack == 1 and spots[0] == "A1"


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", ["opentrons-flex", "opentrons-ot2",
                                         "pylabrobot-starlet"])
def test_partial_pickups_run_on_the_robot_simulators_with_agreeing_ledgers(platform_id):
    result = build_export(*_short_columns(), platform_id, verify=True)
    assert result.replay is not None and result.replay.differences == []
    assert any(p.channels == 8 for p in result.plan.pipettes.pipettes)


@pytest.mark.robots
def test_seven_well_columns_on_the_ot2_use_seven_nozzles_and_run_on_opentrons():
    result = build_export(*_seven_well_columns(), "opentrons-ot2", verify=True)
    assert "start='H1', end='B1'" in result.script  # 7 of 8 nozzles
    # every addition goes by column: one dispense per column and step, none well by well
    adds = [a for a in result.lowered.actions
            if type(a).__name__ == "Dispense" and a.step in (0, 3)]
    assert {a.pipette for a in adds} == {"p300_multi_gen2"}
    assert result.replay is not None and result.replay.differences == []
