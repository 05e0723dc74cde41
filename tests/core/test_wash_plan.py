"""A wash is a plate operation: each cycle fills every target well, then empties them all.

The hygienic policy (the default except on the reference robot, which keeps the paper's
Fig. 5 wash as ``seed``) fills from above with tips that stay clean and empties with
other tips; the simulator measures how long wells stand empty.
"""

from __future__ import annotations

from itertools import groupby

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.compile import compile_protocol
from plateflow.errors import CompileError
from plateflow.model.commands import CommandSequence, Wait
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import Platform, load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import SimulationResult, simulate
from plateflow.simulate.summary import format_summary

ROWS = "ABCDEFGH"


def layout_of(wells: list[str]) -> PlateLayout:
    return PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE, sample="pool")
                              for w in wells])


def elisa(repeats: int = 3) -> StructuredProtocol:
    wash = {"op": "wash", "repeats": repeats, "volume_ul": 300}
    return StructuredProtocol.model_validate({"kit_title": "wash test", "instrument": [
        {"op": "dispense", "reagent": "capture antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 600}, wash,
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 600}, wash,
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100}]})


def full_plate() -> PlateLayout:
    return layout_of([f"{r}{c}" for c in range(1, 13) for r in ROWS])


def plate_touches(sequence: CommandSequence, step: int) -> list[tuple[str, tuple[str, ...]]]:
    """("fill" | "empty", wells) for each plate dispense / aspirate of ``step``."""
    found = []
    for c in sequence.commands:
        if c.step != step:
            continue
        if c.op == "DISPENSE" and c.dest.kind == "plate":
            found.append(("fill", tuple(c.dest.wells)))
        elif c.op == "ASPIRATE" and c.source.kind == "plate":
            found.append(("empty", tuple(c.source.wells)))
    return found


def independent_longest_dry(sequence: CommandSequence, platform: Platform,
                            result: SimulationResult) -> float:
    """Recompute the longest empty interval from the ledger and the command durations."""
    clock, times = 0.0, []
    for command in sequence.commands:
        clock += (command.seconds if isinstance(command, Wait) else 0.0)
        clock += platform.durations_s.get(command.op, 0.0)
        times.append(clock)
    worst = 0.0
    for ledger in result.wells.values():
        volume, since = 0.0, None
        for entry in ledger.entries:
            at = times[entry.index] if entry.index >= 0 else 0.0
            if entry.kind == "add":
                if since is not None:
                    worst = max(worst, at - since)
                since, volume = None, volume + entry.volume_ul
            else:
                volume -= entry.volume_ul
                if volume <= 1e-6:
                    volume, since = 0.0, at
    return worst


@pytest.mark.parametrize("wells", [
    [f"{r}{c}" for c in (1, 2) for r in ROWS],  # whole groups of 4 (rows A-D, E-H)
    ["A1", "A2", "A3", "A4", "B1", "C7"],  # a group of 4 and single wells
    ["B2", "D5", "H12"],  # single wells only
])
def test_each_cycle_fills_every_well_before_emptying_any(bioforge, wells):
    sequence = compile_protocol(elisa(3), layout_of(wells), bioforge, wash_policy="hygienic")
    for step in (2, 5):
        runs = [(kind, [w for _, group in items for w in group])
                for kind, items in groupby(plate_touches(sequence, step), key=lambda t: t[0])]
        # The wells hold capture antibody or conjugate: emptied first, then 3 cycles.
        assert [kind for kind, _ in runs] == ["empty"] + ["fill", "empty"] * 3
        for _, touched in runs:
            assert sorted(touched) == sorted(wells)
    assert simulate(sequence, bioforge).ok


def test_fill_tips_only_meet_the_wash_liquid_and_each_set_is_parked_between_cycles(bioforge):
    wells = ["A1", "A2", "A3", "A4", "B1", "C1"]
    sequence = compile_protocol(elisa(4), layout_of(wells), bioforge, wash_policy="hygienic")
    wash = [c for c in sequence.commands if c.step == 2]
    fills = [c for c in wash if c.op == "DISPENSE" and c.dest.kind == "plate"]
    assert fills and all(c.above for c in fills)
    held, roles = {}, {}
    head = None
    for c in wash:
        if c.op.startswith("SELECT"):
            head = c.op
        elif c.op == "INSTALL":
            held[head] = tuple(c.tips)
        elif c.op == "ASPIRATE":
            role = "fill" if c.source.kind == "reservoir" else "empty"
            assert roles.setdefault(held[head], role) == role  # a tip set keeps its job
    # Two sets per head (4-channel and 1-channel), however many cycles: parked and reused.
    assert len(roles) == 4
    assert sum(1 for c in wash if c.op == "EJECT" and c.park) >= 2 * 4
    result = simulate(sequence, bioforge)
    assert result.ok and result.warnings == []


def test_the_seed_policy_is_the_papers_wash_and_is_reported(fig5_protocol, fig5_layout,
                                                            bioforge):
    assert bioforge.wash_policy == "hygienic"  # the default everywhere; seed is asked for
    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="seed")
    result = simulate(sequence, bioforge)
    assert result.ok
    assert len(result.warnings) == 1 and "seed wash policy" in result.warnings[0]
    assert "Warnings (1):" in format_summary(result, sequence)
    hygienic = compile_protocol(fig5_protocol, fig5_layout, bioforge)
    clean = simulate(hygienic, bioforge)
    assert clean.ok and clean.warnings == []
    assert clean.longest_empty_s < result.longest_empty_s


def test_an_unknown_wash_policy_is_refused(fig5_protocol, fig5_layout, bioforge):
    with pytest.raises(CompileError, match="unknown wash policy 'gentle'"):
        compile_protocol(fig5_protocol, fig5_layout, bioforge, wash_policy="gentle")


def test_the_full_plate_dries_for_minutes_not_the_whole_wash(bioforge):
    protocol, layout = elisa(4), full_plate()
    seed = simulate(compile_protocol(protocol, layout, bioforge, wash_policy="seed"), bioforge)
    sequence = compile_protocol(protocol, layout, bioforge, wash_policy="hygienic")
    hygienic = simulate(sequence, bioforge)
    assert hygienic.ok
    assert hygienic.longest_empty_s <= 5 * 60 < seed.longest_empty_s
    assert hygienic.longest_empty_well
    # Ended by a fill of the next cycle or by the next reagent.
    assert hygienic.longest_empty_step in (2, 3, 5, 6)
    summary = format_summary(hygienic, sequence)
    assert "Longest empty-well time: " in summary


def test_the_ot2_full_plate_plan_keeps_wells_wet_within_five_minutes():
    from plateflow.export.plan import prepare

    plan = prepare(elisa(4), full_plate(), "opentrons-ot2")
    assert plan.simulation.ok and plan.simulation.warnings == []
    assert 0 < plan.simulation.longest_empty_s <= 5 * 60


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(wells=st.sets(st.sampled_from([f"{r}{c}" for r in ROWS for c in range(1, 7)]),
                     min_size=1, max_size=24),
       repeats=st.integers(min_value=1, max_value=4),
       policy=st.sampled_from(["hygienic", "seed"]))
def test_the_simulators_dry_time_matches_the_ledger(wells, repeats, policy):
    bioforge = load_platform("bioforge")
    sequence = compile_protocol(elisa(repeats), layout_of(sorted(wells)), bioforge,
                                wash_policy=policy)
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection
    assert result.longest_empty_s == pytest.approx(
        independent_longest_dry(sequence, bioforge, result))
    assert (result.warnings == []) == (policy == "hygienic")
