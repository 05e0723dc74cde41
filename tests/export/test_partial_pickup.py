"""Partial tip pickup in the exports: the Flex's and PyLabRobot's 8-channel pipette
takes short columns with fewer nozzles; the OT-2 says why it does not."""

from __future__ import annotations

import re

import pytest

from plateflow.export import build_export
from plateflow.export.tips import TipCursor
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
    assert picks and picks[0] == ("H", "12")  # the bottom row of the last column first


def test_a_partial_group_is_addressed_by_its_front_well(flex):
    # a 5-nozzle dispense into rows A-E of column 1 names E1 (under the H1 nozzle)
    assert re.search(r"flex_8channel_1000\.dispense\(\d+(\.\d+)?, plate\['E1'\]", flex.script)
    assert not re.search(r"flex_8channel_1000\.dispense\([^)]*plate\['A1'\]", flex.script)


def test_the_ot2_stays_single_channel_and_says_why():
    result = build_export(*_short_columns(), "opentrons-ot2")
    assert "configure_nozzle_layout" not in result.script
    assert any("well by well" in w and "tip racks" in w for w in result.warnings)
    assert "well by well" in result.script  # the header's assumption lines carry it


def test_the_pylabrobot_script_uses_channel_subsets_and_drops_only_those():
    script = build_export(*_short_columns(), "pylabrobot-starlet").script
    assert re.search(r"pick_up_tips\(spots\([^)]*'D\d+', 'E\d+', 'F\d+', 'G\d+', 'H\d+'\), "
                     r"use_channels=\[0, 1, 2, 3, 4\]\)", script)
    assert "discard_tips(use_channels=[0, 1, 2, 3, 4])" in script


def test_the_tip_cursor_keeps_partial_columns_away_from_full_pickups():
    cursor = TipCursor(channels=8, racks=[0, 1], partial_racks=[1])
    assert cursor.take(3) == (1, ("F12", "G12", "H12"))
    assert cursor.take(5) == (1, ("A12", "B12", "C12", "D12", "E12"))  # rows left above
    assert cursor.take(3) == (1, ("F11", "G11", "H11"))  # no room: the column before
    assert cursor.take() == (0, tuple(f"{r}1" for r in "ABCDEFGH"))
    for _ in range(11):
        cursor.take()  # rack 0 full
    rack, spots = cursor.take()
    assert rack == 1 and spots[0] == "A1"


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", ["opentrons-flex", "pylabrobot-starlet"])
def test_partial_pickups_run_on_the_robot_simulators_with_agreeing_ledgers(platform_id):
    result = build_export(*_short_columns(), platform_id, verify=True)
    assert result.replay is not None and result.replay.differences == []
    assert any(p.channels == 8 for p in result.plan.pipettes.pipettes)
