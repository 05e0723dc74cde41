"""Liquid handling on adherent cells, emptying wells to the last drop, a lid that rides on a
plate move (issue 14, review 7).

* a dispense into wells that hold cells runs slowly against the well wall (OT-2/Flex:
  ``at_wall``, a point off the centre near the rim; PyLabRobot: ``offsets`` and
  ``flow_rates``), whatever the tips hold;
* the aspiration that empties a well draws a margin more than the well holds (air once it
  is empty), within the tip's room, and no other aspiration does; the ledgers count only
  the liquid;
* a lid put on (or taken off) next to a plate move by hand is done at that move's stop, so
  a 37 °C incubation on a robot without a gripper is covered for no stop of its own.
"""

from __future__ import annotations

import re

import pytest
from hypothesis import given
from hypothesis import strategies as st

from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.export.handling import EMPTYING, EMPTYING_CELLS, handling_table
from plateflow.model.handling import ONTO_CELLS
from plateflow.model.layout import default_layout
from plateflow.parse import parse_protocol

MEDIUM_CHANGE = (
    "Medium exchange\n"
    "HEK293 cells were plated yesterday in 120 µL of growth medium per well in A1-H6.\n"
    "Aspirate the spent medium from A1-H6.\n"
    "Add 120 µL of fresh growth medium to A1-H6.")
CYTOTOXICITY = (
    "CCK-8 cytotoxicity readout\n"
    "The cells were seeded the day before in 100 µL medium per well in columns 1-4.\n"
    "Add 10 µL of CCK-8 reagent to every well of columns 1-4, onto the medium.\n"
    "Incubate for 2 h at 37 °C.\n"
    "Read the absorbance at 450 nm.")
PBS_WASH = (
    "PBS rinse before fixation\n"
    "The plate holds adherent cells in 150 µL medium per well in B2-G11 (seeded yesterday).\n"
    "Remove the medium from B2-G11.\n"
    "Wash the cells in B2-G11 twice with 200 µL PBS.\n"
    "Add 100 µL of PBS to B2-G11.")
CELL_TEXTS = {"medium change": MEDIUM_CHANGE, "cytotoxicity": CYTOTOXICITY,
              "PBS wash": PBS_WASH}
ELISA = ("Coat-free ELISA\nAdd 100 µL of sample diluent to each well.\n"
         "Incubate 1 h at room temperature.\nWash 3 times with 300 µL wash buffer.\n"
         "Add 100 µL TMB substrate to each well.\nRead the absorbance at 450 nm.")
PLATFORMS = ["opentrons-ot2", "opentrons-flex", "pylabrobot-starlet"]


def _export(text: str, platform_id: str, verify: bool = False):
    return build_export(parse_protocol(text), default_layout(), platform_id, verify=verify)


def _liquid(result, kind):
    return [a for a in result.lowered.actions if isinstance(a, kind)]


@pytest.mark.parametrize("name", CELL_TEXTS)
@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex"])
def test_an_opentrons_dispense_onto_cells_goes_slowly_down_the_wall(name, platform_id):
    result = _export(CELL_TEXTS[name], platform_id)
    over = set(result.plan.sequence.over_cells)
    onto = [a for a in _liquid(result, act.Dispense) if a.labware == act.PLATE]
    assert onto and all(a.kind == ONTO_CELLS for a in onto if set(a.wells) & over)
    cells = handling_table().of(ONTO_CELLS)
    script = result.script
    plate_dispenses = re.findall(r"\.dispense\([\d.]+, (.+)\)\n", script)
    assert plate_dispenses and all(
        d.startswith("at_wall(plate[") and d.endswith(
            f", {cells.dispense_top_mm:g}, {cells.wall_offset:g})")
        for d in plate_dispenses if "plate[" in d)
    assert re.search(rf"flow_rate\.dispense = min\(default_rates\[.+\]\[1\] \* "
                     rf"{cells.dispense_rate:g}, {cells.max_dispense_ul_s:g}\)  # onto_cells",
                     script)
    assert "from opentrons import protocol_api, types" in script
    assert "return well.top(below_rim).move(types.Point(x=radius * fraction))" in script


@pytest.mark.parametrize("name", CELL_TEXTS)
def test_a_pylabrobot_dispense_onto_cells_is_offset_toward_the_wall_and_slow(name):
    result = _export(CELL_TEXTS[name], "pylabrobot-starlet")
    table = handling_table()
    cells = table.of(ONTO_CELLS)
    rate = cells.dispense_rate * table.pylabrobot_flow_ul_s
    dispenses = [line for line in result.script.splitlines()
                 if "await lh.dispense(at(lw['plate']" in line]
    assert dispenses and all(
        f"flow_rates=[{rate:g}]" in line and "offsets=off_centre(" in line
        and f", {cells.wall_offset:g}), liquid_height=below_rim(" in line for line in dispenses)
    assert "    Coordinate," in result.script


@pytest.mark.parametrize("name", ["medium change", "PBS wash"])  # the two that empty wells
@pytest.mark.parametrize("platform_id", PLATFORMS)
def test_emptying_a_well_draws_more_than_it_holds_within_the_tip(name, platform_id):
    result = _export(CELL_TEXTS[name], platform_id)
    pipettes = {p.name: min(p.max_ul, result.plan.pipettes.tip_capacity_ul)
                for p in result.plan.pipettes.pipettes}
    emptying = [a for a in _liquid(result, act.Aspirate) if a.kind == EMPTYING_CELLS]
    assert emptying
    for a in emptying:
        assert a.air_ul > 0, a
        assert a.volume_ul + a.air_ul <= pipettes[a.pipette] + 1e-9
    # the waste dispense after each lets the air out again; the waste counts only liquid
    actions = [a for a in result.lowered.actions if isinstance(a, act.Aspirate | act.Dispense)]
    for first, second in zip(actions, actions[1:], strict=False):
        if isinstance(first, act.Aspirate) and first.air_ul:
            assert isinstance(second, act.Dispense) and second.labware != act.PLATE
            assert second.air_ul == first.air_ul


def test_the_opentrons_script_aspirates_the_volume_and_its_margin():
    result = _export(MEDIUM_CHANGE, "opentrons-ot2")
    air = handling_table().air_ul(EMPTYING_CELLS, 120, 300)
    assert air > 0
    assert re.search(rf"\.aspirate\({120 + air:g}, off_centre_bottom\(plate\['[A-H]\d+'\], 1, "
                     rf"0\.6\)\)  # 120 µL and {air:g} µL more", result.script)
    assert re.search(rf"\.dispense\({120 + air:g}, waste\['A1'\]\.top\(\)\)", result.script)


def test_a_partial_removal_draws_no_margin():
    """Taking 50 of 150 µL leaves liquid: more would be liquid, not air."""
    text = ("Supernatant sampling\nCells were seeded yesterday in 150 µL medium in A1-H2.\n"
            "Remove 50 µL of the medium from A1-H2.\nAdd 50 µL of fresh medium to A1-H2.")
    result = _export(text, "opentrons-ot2")
    plate = [a for a in _liquid(result, act.Aspirate) if a.labware == act.PLATE]
    assert plate and all(a.air_ul == 0 and a.volume_ul == 50 for a in plate)


def test_a_plain_elisa_keeps_its_dispenses_and_over_aspirates_only_its_emptyings():
    result = _export(ELISA, "opentrons-ot2")
    assert "at_wall" not in result.script and "types" not in result.script.split("\n\n")[1]
    assert all(a.kind != ONTO_CELLS for a in _liquid(result, act.Dispense))
    aspirations = _liquid(result, act.Aspirate)
    assert any(a.air_ul for a in aspirations)
    assert all(a.kind == EMPTYING for a in aspirations if a.air_ul)


@given(volume=st.floats(1, 1000), capacity=st.floats(1, 1000),
       kind=st.sampled_from([EMPTYING, EMPTYING_CELLS, "aqueous", "wash"]))
def test_the_margin_stays_within_the_tip_and_only_empties(volume, capacity, kind):
    table = handling_table()
    air = table.air_ul(kind, volume, capacity)
    assert air >= 0
    assert air == 0 or volume + air <= capacity + 1e-3
    if kind not in (EMPTYING, EMPTYING_CELLS):
        assert air == 0


def test_a_lid_at_37_c_rides_on_the_plate_moves_by_hand_of_the_ot2():
    result = _export(CYTOTOXICITY, "opentrons-ot2")
    sequence = result.plan.sequence
    assert any(c.op == "CAP_CLOSE" for c in sequence.commands)  # covered, not refused
    lowered = result.lowered
    assert not any(act.LID_ON in p or act.LID_OFF in p
                   for p in lowered.pauses if p.startswith(("Put the lid", "Take the lid")))
    assert any(m.startswith(act.LID_ON + " Then: Move the plate to:")
               for m in lowered.hand_moves)
    assert len(lowered.pauses) + len(lowered.hand_moves) == 2  # onto the module, back and read
    assert "lid at 2 of them" in result.script


@pytest.mark.robots
@pytest.mark.parametrize("name", CELL_TEXTS)
@pytest.mark.parametrize("platform_id", PLATFORMS)
def test_the_cell_scripts_run_on_the_robot_simulators_with_agreeing_ledgers(name,
                                                                            platform_id):
    result = _export(CELL_TEXTS[name], platform_id, verify=True)
    assert result.replay is not None and result.replay.differences == []
