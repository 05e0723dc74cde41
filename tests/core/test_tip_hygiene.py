"""Tip hygiene as simulator rules: a tip that touched wells or the waste never re-enters a source.

The sequences here are written by hand, so that each rule is seen on its own: the
simulator must judge them without knowing how the compiler plans a wash.
"""

from __future__ import annotations

import pytest

from plateflow.model.commands import (
    Aspirate,
    Dispense,
    Eject,
    Install,
    Mix,
    PlateWells,
    ReservoirPosition,
    Select1Channel,
    SolutionWaste,
)
from plateflow.simulate import simulate

RES = {2: "buffer", 3: "substrate"}


def draw(volume: float, position: int = 2) -> Aspirate:
    return Aspirate(source=ReservoirPosition(position=position), volume_ul=volume)


def into(well: str, volume: float, *, above: bool = False) -> Dispense:
    return Dispense(dest=PlateWells(wells=[well]), volume_ul=volume, above=above)


def out_of(well: str, volume: float) -> Aspirate:
    return Aspirate(source=PlateWells(wells=[well]), volume_ul=volume)


def start() -> list:
    return [Select1Channel(), Install(tips=[0])]


@pytest.mark.parametrize("contact", [
    # emptied a well, then the waste
    [draw(100), into("A1", 100), Eject(), Install(tips=[1]), out_of("A1", 100),
     Dispense(dest=SolutionWaste(), volume_ul=100)],
    # dispensed into liquid from below its surface
    [draw(100), into("A1", 100), Eject(), Install(tips=[1]), draw(50), into("A1", 50)],
    # mixed in a well
    [draw(100), into("A1", 100), Mix(location=PlateWells(wells=["A1"]), volume_ul=50,
                                      cycles=2)],
])
def test_a_tip_that_touched_wells_or_waste_is_refused_at_the_source(sequence_of, bioforge,
                                                                     contact):
    commands = [*start(), *contact, draw(20, 3)]
    result = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    assert not result.ok
    assert result.rejection.index == len(commands) - 1
    assert result.rejection.op == "ASPIRATE"
    assert "tip hygiene" in result.rejection.reason
    assert "reservoir 3" in result.rejection.reason


def test_dispensing_from_above_or_into_empty_wells_keeps_the_tip_clean(sequence_of, bioforge):
    commands = [*start(), draw(100), into("A1", 100),  # empty well: bottom is fine
                draw(100), into("A1", 100, above=True),  # liquid there: from above
                draw(100), into("B1", 100), draw(50)]
    result = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    assert result.ok, result.rejection
    assert result.wells["A1"].final_volume_ul == 200


def test_parked_tips_come_back_with_what_they_touched(sequence_of, bioforge):
    commands = [*start(), draw(100), into("A1", 100), Eject(), Install(tips=[1]),
                out_of("A1", 100), Dispense(dest=SolutionWaste(), volume_ul=100),
                Eject(park=True), Install(tips=[2]), Eject(), Install(tips=[1]), draw(10)]
    result = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    assert not result.ok and result.rejection.index == len(commands) - 1
    assert "tip 1 touched the contents of well A1" in result.rejection.reason


def test_a_parked_tip_can_be_picked_up_again_but_a_dropped_one_cannot(sequence_of, bioforge):
    parked = [*start(), draw(100), into("A1", 100), Eject(park=True), Install(tips=[0]),
              draw(100), into("B1", 100)]
    assert simulate(sequence_of(*parked, reservoirs=RES), bioforge).ok
    dropped = [*start(), draw(100), into("A1", 100), Eject(), Install(tips=[0])]
    result = simulate(sequence_of(*dropped, reservoirs=RES), bioforge)
    assert not result.ok and "already used" in result.rejection.reason


def test_tips_holding_liquid_are_not_parked(sequence_of, bioforge):
    commands = [*start(), draw(100), into("A1", 60), Eject(park=True)]
    result = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    assert not result.ok and result.rejection.op == "EJECT"
    assert "liquid in the tips" in result.rejection.reason


def test_the_seed_wash_policy_runs_but_counts_every_dirty_return(sequence_of, bioforge):
    cycle = [draw(100), into("A1", 100), out_of("A1", 100),
             Dispense(dest=SolutionWaste(), volume_ul=100)]
    commands = [*start(), *cycle, *cycle, *cycle]
    hygienic = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    assert not hygienic.ok and "tip hygiene" in hygienic.rejection.reason
    seed = simulate(sequence_of(*commands, reservoirs=RES, wash_policy="seed"), bioforge)
    assert seed.ok
    assert len(seed.warnings) == 1
    assert "2 aspiration(s) from reservoir 2 (buffer)" in seed.warnings[0]


def test_compiled_dispenses_into_liquid_go_from_above(bioforge):
    from plateflow.compile import compile_protocol
    from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
    from plateflow.model.protocol import StructuredProtocol

    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="s") for r in "AB" for c in range(1, 6)])
    protocol = StructuredProtocol.model_validate({"kit_title": "t", "instrument": [
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 50}]})
    sequence = compile_protocol(protocol, layout, bioforge)
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection
    plate = [c for c in sequence.commands if c.op == "DISPENSE" and c.dest.kind == "plate"]
    assert {c.above for c in plate if c.step == 0} == {False}  # empty wells
    assert {c.above for c in plate if c.step == 1} == {True}  # into the substrate


def test_a_sequence_that_names_no_wash_policy_gets_the_platforms(bioforge):
    from plateflow.model.commands import CommandSequence
    from plateflow.model.platform import load_platform

    cycle = [draw(100), into("A1", 100), out_of("A1", 100),
             Dispense(dest=SolutionWaste(), volume_ul=100), draw(100)]
    unsaid = CommandSequence(platform="bioforge", commands=[*start(), *cycle], reservoirs=RES)
    assert not simulate(unsaid, bioforge).ok  # the reference robot's policy is hygienic
    seed = load_platform("bioforge").model_copy(update={"wash_policy": "seed"})
    result = simulate(unsaid, seed)
    assert result.ok and len(result.warnings) == 1
