"""A drop too small to fall off the tip (compile/drops.py, simulate/drops.py).

A dispense from the top of a well of a few µL leaves the drop hanging on the tip: the well
gets nothing.  A platform whose head touches tips off (the Opentrons ones) follows it with
a touch on the wall; one that cannot (bioforge, PyLabRobot) dispenses in contact with the
well's contents, and fresh tips take every group, since they touched what the wells hold.
"""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.errors import CompileError
from plateflow.model.commands import (
    Aspirate,
    Dispense,
    Install,
    PlateWells,
    ReservoirPosition,
    Select1Channel,
)
from plateflow.model.handling import drop_hangs, handling_table
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate
from plateflow.simulate.clock import Clock


def _layout() -> PlateLayout:
    return PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample="s")
                              for c in (1, 2) for r in "ABCDEFGH"])


def _protocol(small_ul: float) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "small", "instrument": [
        {"op": "dispense", "reagent": "assay buffer", "volume_ul": 100},
        {"op": "dispense", "reagent": "inhibitor", "volume_ul": small_ul}]})


def _second_step(sequence) -> list:
    return [c for c in sequence.commands if c.step == 1]


@pytest.mark.parametrize("small_ul", [2, 4, 10])
def test_without_a_touch_off_a_small_drop_goes_in_contact_with_fresh_tips_per_group(small_ul):
    platform = load_platform("bioforge")
    sequence = compile_protocol(_protocol(small_ul), _layout(), platform)
    step = _second_step(sequence)
    dispenses = [c for c in step if c.op == "DISPENSE"]
    assert dispenses and all(not c.above and not c.touch_off for c in dispenses)
    # every draw from the source is made with tips that never touched a well's contents
    ops = [c.op for c in step if c.op in ("INSTALL", "ASPIRATE", "DISPENSE")]
    assert ops == ["INSTALL", "ASPIRATE", "DISPENSE"] * len(dispenses)
    assert any(a.parameter == "small_drop" and a.value == "contact" and a.step == 1
               for a in sequence.assumptions)
    result = simulate(sequence, platform)
    assert result.ok, result.rejection


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex"])
def test_a_platform_that_touches_off_keeps_the_dispense_on_top_and_its_tips(platform_id):
    platform = load_platform(platform_id)
    sequence = compile_protocol(_protocol(3), _layout(), platform)
    step = _second_step(sequence)
    dispenses = [c for c in step if c.op == "DISPENSE"]
    assert dispenses and all(c.above and c.touch_off for c in dispenses)
    assert sum(c.op == "INSTALL" for c in step) < len(dispenses)  # the tips go back clean
    result = simulate(sequence, platform)
    assert result.ok, result.rejection


def test_a_volume_that_falls_off_the_tip_is_dispensed_from_the_top_as_before():
    sequence = compile_protocol(_protocol(50), _layout(), load_platform("bioforge"))
    dispenses = [c for c in _second_step(sequence) if c.op == "DISPENSE"]
    assert dispenses and all(c.above and not c.touch_off for c in dispenses)
    assert not any(a.parameter == "small_drop" for a in sequence.assumptions)


def test_the_hanging_drop_comes_from_the_table_by_tip_capacity():
    table = handling_table()
    assert table.hanging_drop(300) == table.hanging_drop_ul[300]
    assert table.hanging_drop(20) == table.hanging_drop_ul[50]  # a smaller tip: its row
    assert table.hanging_drop(5000) == table.hanging_drop_ul[1000]  # larger: the last row
    assert drop_hangs(3, 300) and not drop_hangs(50, 300) and drop_hangs(12, 1000)
    assert not drop_hangs(12, 300)


def _top_dispense(volume: float, *, above: bool = True, touch_off: bool = False) -> list:
    return [Select1Channel(), Install(tips=[0]),
            Aspirate(source=ReservoirPosition(position=2), volume_ul=100),
            Dispense(dest=PlateWells(wells=["A1"]), volume_ul=100),
            Aspirate(source=ReservoirPosition(position=2), volume_ul=volume),
            Dispense(dest=PlateWells(wells=["A1"]), volume_ul=volume, above=above,
                     touch_off=touch_off)]


def test_the_simulator_refuses_a_drop_left_on_the_tip(sequence_of):
    sequence = sequence_of(*_top_dispense(3), reservoirs={2: "buffer"})
    result = simulate(sequence, load_platform("bioforge"))
    assert not result.ok and "stays on the 300 µL tip" in result.rejection.reason
    assert "in contact" in result.rejection.reason
    ot2 = simulate(sequence, load_platform("opentrons-ot2"))
    assert not ot2.ok and "touch the tip off" in ot2.rejection.reason


def test_the_simulator_takes_a_touch_off_only_where_the_head_can_and_from_the_top(sequence_of):
    touched = sequence_of(*_top_dispense(3, touch_off=True), reservoirs={2: "buffer"})
    assert simulate(touched, load_platform("opentrons-ot2")).ok
    refused = simulate(touched, load_platform("bioforge"))
    assert not refused.ok and "cannot touch a tip off" in refused.rejection.reason
    below = sequence_of(*_top_dispense(3, above=False, touch_off=True), reservoirs={2: "b"})
    refused = simulate(below, load_platform("opentrons-ot2"))
    assert not refused.ok and "set above" in refused.rejection.reason


def test_a_touch_off_takes_its_time_on_the_clock(sequence_of):
    platform = load_platform("opentrons-ot2")
    plain, touched = (Dispense(dest=PlateWells(wells=["A1"]), volume_ul=3, above=True,
                               touch_off=flag) for flag in (False, True))
    seconds = [Clock(platform, sequence_of(c)).seconds(c) for c in (plain, touched)]
    assert seconds[1] - seconds[0] == pytest.approx(platform.durations_s["TOUCH_OFF"])


@pytest.mark.parametrize(("platform_id", "touches"), [("bioforge", False),
                                                      ("opentrons-ot2", True)])
def test_a_wash_fill_of_a_few_ul_is_touched_off_or_dispensed_in_contact(platform_id, touches):
    platform = load_platform(platform_id)
    protocol = StructuredProtocol.model_validate({"kit_title": "small wash", "instrument": [
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 20},
        {"op": "wash", "repeats": 2, "volume_ul": 5, "reagent": "PBST"}]})
    sequence = compile_protocol(protocol, _layout(), platform)
    assert simulate(sequence, platform).ok
    fills = [c for c in _second_step(sequence) if c.op == "DISPENSE" and c.dest.kind == "plate"]
    assert fills and all(c.above == touches and c.touch_off == touches for c in fills)
    if not touches:  # each fill group's tips are dropped: never back to the wash liquid
        ops = [c.op for c in _second_step(sequence)]
        fill_then = [ops[i + 1] for i, c in enumerate(_second_step(sequence))
                     if c.op == "DISPENSE" and c.dest.kind == "plate"]
        assert set(fill_then) == {"EJECT"}


def test_a_drop_wider_than_the_well_opening_goes_into_the_well():
    # a 1536 well is some 1.7 mm wide: a drop of 4 µL (2 mm across) meets its walls
    assert drop_hangs(2, 300, 1536) and not drop_hangs(4, 300, 1536)
    assert drop_hangs(10, 300, 384) and drop_hangs(10, 300, 96) and drop_hangs(4, 300)
    wells = [f"{r}{c}" for c in (1, 2) for r in "ABCD"]
    layout = PlateLayout(plate={"size": 1536}, wells=[
        WellAssignment(well=w, role=WellRole.SAMPLE, sample="s") for w in wells])
    platform = load_platform("bioforge")
    for small_ul, contact in ((4, False), (1.5, True)):
        protocol = StructuredProtocol.model_validate({"kit_title": "1536", "instrument": [
            {"op": "dispense", "reagent": "assay buffer", "volume_ul": 4},
            {"op": "dispense", "reagent": "inhibitor", "volume_ul": small_ul}]})
        sequence = compile_protocol(protocol, layout, platform)
        dispenses = [c for c in _second_step(sequence) if c.op == "DISPENSE"]
        assert dispenses and all(c.above != contact for c in dispenses)
        assert simulate(sequence, platform).ok


def test_more_contact_tips_than_the_deck_holds_is_refused_with_the_reason():
    layout = PlateLayout(plate={"size": 384}, wells=[
        WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample="s")
        for c in range(1, 25) for r in "ABCDEFGHIJKLMNOP"])
    with pytest.raises(CompileError) as error:
        compile_protocol(_protocol(5), layout, load_platform("bioforge"))
    message = str(error.value)
    assert "step 2" in message and "drop that stays on the tip" in message
    assert "by hand" in message and "smaller tips" not in message



def test_tips_spent_by_earlier_contact_steps_are_refused_with_the_drop_reason():
    # our blind set's 384-well FRET screen (5 µL compounds per column, 10 µL enzyme, 5 µL
    # substrate): the deck's tips run out at the substrate's first pickup, before its own
    # drop is placed; the reason is still the drops, never a tip policy that cannot help
    from pathlib import Path

    from plateflow.model.layout_io import read_layout
    from plateflow.parse import parse_protocol

    case = Path(__file__).parents[2] / "benchmarks" / "blind21" / "blind21o_09"
    protocol = parse_protocol(case.with_suffix(".txt").read_text(encoding="utf-8"))
    layout = read_layout(f"{case}_layout.csv")
    with pytest.raises(CompileError) as error:
        compile_protocol(protocol, layout, load_platform("bioforge"))
    message = str(error.value)
    assert "drop that stays on the tip" in message and "tip policy" not in message
    assert compile_protocol(protocol, layout, load_platform("opentrons-ot2")).commands
