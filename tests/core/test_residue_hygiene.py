"""Emptied wells keep a film of what they held: a tip dispensing into them from the bottom
touches that residue and may not go back into a shared source (simulate/hygiene.py)."""

from __future__ import annotations

import pytest

from plateflow.model.commands import (
    Aspirate,
    Dispense,
    Eject,
    Install,
    PlateWells,
    ReservoirPosition,
    Select1Channel,
    SolutionWaste,
)
from plateflow.simulate import simulate

RES = {2: "wash buffer", 3: "substrate", 4: "conjugate"}


def draw(volume: float, position: int) -> Aspirate:
    return Aspirate(source=ReservoirPosition(position=position), volume_ul=volume)


def into(well: str, volume: float, *, above: bool = False) -> Dispense:
    return Dispense(dest=PlateWells(wells=[well]), volume_ul=volume, above=above)


def emptied(well: str, volume: float, tip: int) -> list:
    """A fresh tip empties ``well`` into the waste and is dropped."""
    return [Install(tips=[tip]), Aspirate(source=PlateWells(wells=[well]), volume_ul=volume),
            Dispense(dest=SolutionWaste(), volume_ul=volume), Eject()]


@pytest.mark.parametrize("held", [2, 4])  # washed with buffer / emptied of conjugate
def test_a_bottom_dispense_into_an_emptied_well_dirties_the_tip(sequence_of, bioforge, held):
    commands = [Select1Channel(), Install(tips=[0]), draw(100, held), into("A1", 100),
                Eject(), *emptied("A1", 100, 1), Install(tips=[2]), draw(100, 3),
                into("A1", 50), into("B1", 50), draw(50, 3)]
    result = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    assert not result.ok
    assert result.rejection.index == len(commands) - 1
    assert f"residue of {RES[held]} in emptied well A1" in result.rejection.reason
    assert "reservoir 3" in result.rejection.reason


def test_from_above_or_into_never_used_wells_the_tip_stays_clean(sequence_of, bioforge):
    commands = [Select1Channel(), Install(tips=[0]), draw(100, 2), into("A1", 100), Eject(),
                *emptied("A1", 100, 1), Install(tips=[2]), draw(100, 3),
                into("A1", 50, above=True), into("C1", 50), draw(50, 3), into("D1", 50)]
    result = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    assert result.ok, result.rejection


@pytest.mark.parametrize("substrate", ["TMB substrate", "pNPP", "resorufin developer"])
def test_a_substrate_after_a_wash_is_dispensed_from_above(bioforge, substrate):
    from plateflow.compile import compile_protocol
    from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
    from plateflow.model.protocol import StructuredProtocol

    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="s") for r in "ABC" for c in range(1, 4)])
    protocol = StructuredProtocol.model_validate({"kit_title": "t", "instrument": [
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 600},
        {"op": "wash", "repeats": 2, "volume_ul": 300},
        {"op": "dispense", "reagent": substrate, "volume_ul": 100}]})
    sequence = compile_protocol(protocol, layout, bioforge)
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection
    last = [c for c in sequence.commands if c.op == "DISPENSE" and c.dest.kind == "plate"
            and c.step == 3]
    assert last and all(c.above for c in last)
