"""Partial tip pickup: an 8-channel head picking up 2-7 tips for a short column.

Grouping (compile/grouping.py), the compiler's tip columns (compile/tips.py) and the
simulator's checks of nozzle layouts and rack columns (simulate/simulator.py).
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.compile import compile_protocol
from plateflow.compile.grouping import is_head_group, plan_blocks
from plateflow.export.heads import with_pipettes
from plateflow.export.tips import TipCursor
from plateflow.model.commands import CommandSequence, Eject, Install, SelectChannels
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate

FLEX = load_platform("opentrons-flex")
OT2 = load_platform("opentrons-ot2")
# The OT-2 with its p20 pair mounted: the deck refuses the p20 multi's partial pickups.
OT2_P20 = with_pipettes(OT2, next(s for s in OT2.backend.pipette_sets  # type: ignore[union-attr]
                                  if s.label.startswith("p20 GEN2")))
PLATE = PlateFormat()


def _layout(wells: list[str]) -> PlateLayout:
    return PlateLayout(name="short columns", wells=[
        WellAssignment(well=w, role=WellRole.SAMPLE, sample=f"S{n}") for n, w in
        enumerate(wells)])


def _column(column: int, rows: str) -> list[str]:
    return [f"{r}{column}" for r in rows]


@pytest.mark.parametrize(("wells", "sizes"), [
    (_column(1, "ABCDEFG") + _column(2, "ABCDEFG"), [7]),          # 7 of 8 rows
    (_column(1, "BCDEFG") + _column(2, "BCDEFG") + _column(3, "BCDEFG"), [6]),  # cell plate
    (_column(1, "ABCDE") + _column(2, "ABCDE") + _column(3, "ABC") + _column(4, "ABC"),
     [5, 3]),
])
def test_short_columns_go_to_the_wide_head_with_as_many_nozzles_as_wells(wells, sizes):
    blocks = plan_blocks(wells, FLEX, PLATE, 100)
    partial = [(head.channels, groups) for head, groups in blocks if head.partial_of]
    assert [size for size, _ in partial] == sizes
    for size, groups in partial:
        assert all(len(g) == size for g in groups)
    assert not [h for h, _ in blocks if h.channels == 1]  # nothing left for the single


def test_a_lone_pair_does_not_pay_for_its_tip_pickup_but_several_do():
    pair = _column(1, "AB")
    assert [h.channels for h, _ in plan_blocks(pair, FLEX, PLATE, 50)] == [1]
    pairs = pair + _column(2, "AB") + _column(3, "AB")
    assert [h.channels for h, _ in plan_blocks(pairs, FLEX, PLATE, 50)] == [2]


def test_no_partial_pickup_where_the_platform_keeps_the_head_whole():
    wells = _column(1, "ABCDE") + _column(2, "ABCDE")
    assert [h.channels for h, _ in plan_blocks(wells, OT2_P20, PLATE, 100)] == [1]
    assert [h.channels for h, _ in plan_blocks(wells, OT2, PLATE, 100)] == [5]  # 5 nozzles
    assert [h.channels for h, _ in plan_blocks(wells, FLEX, PLATE, 100, partial=False)] == [1]


def _dispense_protocol() -> StructuredProtocol:
    return StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "blocking buffer", "volume_ul": 150},
        {"op": "dispense", "reagent": "substrate", "volume_ul": 50}]})


def test_a_compiled_run_picks_up_tips_from_the_bottom_of_a_column_and_simulates():
    layout = _layout(_column(1, "ABCDE") + _column(2, "ABCDE") + _column(3, "ABC"))
    sequence = compile_protocol(_dispense_protocol(), layout, FLEX)
    result = simulate(sequence, FLEX)
    assert result.ok, result.rejection
    selects = {c.channels for c in sequence.commands if isinstance(c, SelectChannels)}
    assert {5, 3} <= selects
    rows = FLEX.tips.rows
    for command in sequence.commands:
        if isinstance(command, Install) and len(command.tips) in (3, 5):
            column = command.tips[0] // rows
            assert all(t // rows == column for t in command.tips)
    # fewer commands than one well at a time
    whole = compile_protocol(_dispense_protocol(), layout, OT2)
    assert len(sequence.commands) < len(whole.commands)


def _run(commands: list) -> object:
    sequence = CommandSequence(platform=FLEX.id, commands=commands, wells=["A1"])
    return simulate(sequence, FLEX)


def test_the_simulator_refuses_a_partial_pickup_over_unused_tips():
    # The H1 nozzle leads: the idle nozzles hang over the rows behind (toward row A), so a
    # pickup of a column's front rows while its back rows hold tips would land on them
    # (Opentrons' wells_covered_by_physical_pipette covers A-H for H1 at H, 4 nozzles)
    last = FLEX.tips.total - 8  # the last rack column: tips last..last+7, row A first
    front = _run([SelectChannels(channels=3), Install(tips=[last + 5, last + 6, last + 7])])
    assert not front.ok and "back row (A) forward" in front.rejection.message()
    back = _run([SelectChannels(channels=3), Install(tips=[last, last + 1, last + 2]),
                 Eject(), Install(tips=[last + 3, last + 4, last + 5])])
    assert back.ok, back.rejection
    split = _run([SelectChannels(channels=2), Install(tips=[last - 1, last])])
    assert not split.ok and "one rack column" in split.rejection.message()


def test_a_full_pickup_never_lands_on_a_started_column():
    last = FLEX.tips.total - 8
    result = _run([SelectChannels(channels=3), Install(tips=[last, last + 1, last + 2]),
                   Eject(), SelectChannels(channels=8), Install(tips=list(range(last, last + 8)))])
    assert not result.ok and "already used" in result.rejection.message()


def test_the_nozzle_layout_changes_only_without_tips_and_partial_tips_are_not_parked():
    last = FLEX.tips.total - 8
    held = _run([SelectChannels(channels=8), Install(tips=list(range(8))),
                 SelectChannels(channels=3)])
    assert not held.ok and "EJECT them first" in held.rejection.message()
    parked = _run([SelectChannels(channels=3), Install(tips=[last, last + 1, last + 2]),
                   Eject(park=True)])
    assert not parked.ok and "cannot put tips back" in parked.rejection.message()



WELLS = [f"{r}{c}" for c in range(1, 13) for r in "ABCDEFGH"]


@settings(max_examples=60, deadline=None)
@given(st.sets(st.sampled_from(WELLS), min_size=1, max_size=60),
       st.sampled_from([5.0, 50.0, 150.0]))
def test_blocks_cover_every_well_once_with_one_nozzle_per_well(wells, volume):
    blocks = plan_blocks(sorted(wells), FLEX, PLATE, volume)
    seen = [w for _, groups in blocks for g in groups for w in g]
    assert sorted(seen) == sorted(wells)
    for head, groups in blocks:
        for group in groups:
            assert len(group) == head.channels
            if head.channels > 1:
                assert is_head_group(group, PLATE, "column", 1)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from([None, 2, 3, 5, 7]), min_size=1, max_size=30))
def test_the_tip_cursor_never_hands_out_a_spot_twice(pickups):
    cursor = TipCursor(channels=8, racks=[0, 1], partial_racks=[1])
    taken: set[tuple[int, str]] = set()
    full_columns: set[tuple[int, str]] = set()
    for nozzles in pickups:
        if cursor.exhausted(nozzles):
            break
        rack, spots = cursor.take(nozzles)
        assert len(spots) == (nozzles or 8)
        assert len({s[1:] for s in spots}) == 1  # one rack column
        assert not {(rack, s) for s in spots} & taken
        if nozzles is None:
            assert spots[0][0] == "A"
            full_columns.add((rack, spots[0][1:]))
        else:
            assert rack == 1 and spots[-1][0] in "ABCDEFGH"
            assert (rack, spots[0][1:]) not in full_columns
            # the H1 nozzle goes to spots[-1]; the idle nozzles behind the active ones must
            # come down on empty spots or beyond the rack's back edge (A), never on a tip
            column = spots[0][1:]
            behind = "ABCDEFGH"[: "ABCDEFGH".index(spots[0][0])]
            idle = behind[max(0, len(behind) - (8 - len(spots))):]
            assert all((rack, f"{row}{column}") in taken for row in idle)
        taken |= {(rack, s) for s in spots}
