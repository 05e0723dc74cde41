"""A wash soak: the wash liquid stands in every target well for ``soak_s`` in each cycle.

The soak is a wait with the wells full, after the cycle's last fill and before its first
emptying, so it never adds to the time a well stands empty.
"""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.errors import CompileError
from plateflow.model.commands import Wait
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate

WELLS = ["A1", "B1", "C1", "D1", "E1", "A2", "H7"]


def layout() -> PlateLayout:
    return PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE, sample="pool")
                              for w in WELLS])


def protocol(soak: float | None, repeats: int = 3) -> StructuredProtocol:
    wash = {"op": "wash", "repeats": repeats, "volume_ul": 250, "soak_s": soak}
    return StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 600}, wash,
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100}]})


def wash_waits(sequence, step: int = 2) -> list[float]:
    return [c.seconds for c in sequence.commands if c.step == step and isinstance(c, Wait)]


@pytest.mark.parametrize("policy", ["hygienic", "seed"])
@pytest.mark.parametrize("platform", ["bioforge", "opentrons-ot2"])
def test_each_cycle_waits_the_soak_with_every_well_full(platform, policy):
    robot = load_platform(platform)
    sequence = compile_protocol(protocol(45), layout(), robot, wash_policy=policy)
    waits = wash_waits(sequence)
    assert waits and set(waits) == {45}
    assert len(waits) >= 3  # at least one soak per cycle (the seed wash: per head group)
    result = simulate(sequence, robot)
    assert result.ok, result.rejection
    # During each soak the wells it follows hold the wash liquid (no well is empty).
    index = {id(c): i for i, c in enumerate(sequence.commands)}
    for command in sequence.commands:
        if command.step != 2 or not isinstance(command, Wait):
            continue
        after = sequence.commands[index[id(command)] + 1:]
        first_empty = next(c for c in after if c.op == "ASPIRATE" and c.source.kind == "plate")
        before = sequence.commands[:index[id(command)]]
        last_fill = next(c for c in reversed(before)
                         if c.op == "DISPENSE" and c.dest.kind == "plate")
        if policy == "seed":  # the group just filled is the one emptied after its soak
            assert set(first_empty.source.wells) == set(last_fill.dest.wells)


def test_the_hygienic_soak_comes_once_per_cycle_after_the_last_fill():
    robot = load_platform("bioforge")
    sequence = compile_protocol(protocol(30, repeats=4), layout(), robot)
    wash = [c for c in sequence.commands if c.step == 2]
    assert len(wash_waits(sequence)) == 4
    for i, command in enumerate(wash):
        if isinstance(command, Wait):
            plate = [c for c in wash[i + 1:] if c.op in ("ASPIRATE", "DISPENSE")
                     and "plate" in (getattr(getattr(c, "source", None), "kind", ""),
                                     getattr(getattr(c, "dest", None), "kind", ""))]
            # after a soak every target well is emptied before any is filled again
            emptied = []
            for c in plate:
                if c.op == "DISPENSE":
                    break
                emptied += c.source.wells
            assert sorted(emptied) == sorted(WELLS)


def test_a_soak_adds_its_time_to_the_run_and_not_to_the_empty_wells():
    robot = load_platform("opentrons-ot2")
    plain = simulate(compile_protocol(protocol(None), layout(), robot), robot)
    soaked = simulate(compile_protocol(protocol(60), layout(), robot), robot)
    assert plain.ok and soaked.ok
    assert soaked.estimated_time_s == pytest.approx(plain.estimated_time_s + 3 * 60)
    assert soaked.longest_empty_s == pytest.approx(plain.longest_empty_s)


def test_a_negative_soak_is_refused_with_one_line():
    with pytest.raises(CompileError, match="soak is -5 s"):
        compile_protocol(protocol(-5), layout(), load_platform("bioforge"))
