"""A serial chain in the compiler and the simulator's ledger: stage by stage, 8 channels
where a whole column moves, the stated mixing volume, the calibrant halved each step."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.errors import CompileError
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import DispenseStep, StructuredProtocol, TransferStep
from plateflow.simulate import simulate

ROWS = "ABCDEFGH"


def _layout(wells: list[str]) -> PlateLayout:
    return PlateLayout(plate=PlateFormat(size=96), wells=[
        WellAssignment(well=w, role=WellRole.SAMPLE, sample="S") for w in wells])


def _run(steps, wells, platform_id="opentrons-ot2"):
    platform = load_platform(platform_id)
    sequence = compile_protocol(StructuredProtocol(instrument=steps), _layout(wells), platform)
    result = simulate(sequence, platform)
    assert result.ok, result.rejection
    return sequence, result


def _across(columns: int, **transfer) -> list:
    first = [f"{r}1" for r in ROWS]
    sources = [f"{r}{c}" for c in range(1, columns) for r in ROWS]
    targets = [f"{r}{c + 1}" for c in range(1, columns) for r in ROWS]
    rest = [f"{r}{c}" for c in range(2, columns + 1) for r in ROWS]
    return [DispenseStep(reagent="buffer", volume_ul=100, target=rest),
            DispenseStep(reagent="compound", volume_ul=200, target=first),
            TransferStep(reagent="compound", volume_ul=100, sources=sources, targets=targets,
                         **transfer)]


@pytest.mark.parametrize("columns", [3, 6, 11])
def test_a_chain_across_columns_moves_whole_columns_in_order(columns: int) -> None:
    wells = [f"{r}{c}" for c in range(1, columns + 1) for r in ROWS]
    sequence, result = _run(_across(columns, mix_cycles=3), wells)
    drawn = [c.source.wells for c in sequence.commands
             if c.op == "ASPIRATE" and c.rule.startswith("2.4")]
    assert drawn == [[f"{r}{c}" for r in ROWS] for c in range(1, columns)]  # 8 at a time
    mixes = [c for c in sequence.commands if c.op == "MIX" and c.rule.startswith("2.4")]
    assert len(mixes) == columns - 1 and all(m.cycles == 3 for m in mixes)
    # the ledger: the compound's share halves at every step along the row
    last = len(sequence.commands)
    for c in range(1, columns + 1):
        parts = result.wells[f"A{c}"].contents_after(last)
        share = parts.get("compound", 0.0) / sum(parts.values())
        assert share == pytest.approx(0.5 ** (c - 1))


def test_the_stated_mixing_volume_is_used() -> None:
    wells = [f"{r}{c}" for c in (1, 2, 3) for r in ROWS]
    sequence, _ = _run(_across(3, mix_cycles=5, mix_volume_ul=40), wells)
    mixes = [c for c in sequence.commands if c.op == "MIX" and c.rule.startswith("2.4")]
    assert mixes and all(m.volume_ul == 40 for m in mixes)


def test_a_chain_down_a_column_runs_one_well_at_a_time_on_a_single_channel() -> None:
    wells = [f"{r}1" for r in "ABCD"]
    steps = [DispenseStep(reagent="diluent", volume_ul=50, target=["B1", "C1", "D1"]),
             DispenseStep(reagent="standard", volume_ul=100, target=["A1"]),
             TransferStep(reagent="standard", volume_ul=50, sources=["A1", "B1", "C1"],
                          targets=["B1", "C1", "D1"], mix_cycles=2)]
    sequence, result = _run(steps, wells, "bioforge")
    drawn = [c.source.wells for c in sequence.commands
             if c.op == "ASPIRATE" and c.rule.startswith("2.4")]
    assert drawn == [["A1"], ["B1"], ["C1"]]
    assert result.wells["D1"].contents_after(len(sequence.commands))["standard"] == \
        pytest.approx(12.5)


def test_a_chain_that_overfills_a_well_is_refused() -> None:
    wells = [f"{r}1" for r in "ABC"]
    steps = [DispenseStep(reagent="diluent", volume_ul=330, target=["B1", "C1"]),
             DispenseStep(reagent="standard", volume_ul=100, target=["A1"]),
             TransferStep(reagent="standard", volume_ul=50, sources=["A1", "B1"],
                          targets=["B1", "C1"])]
    platform = load_platform("bioforge")
    with pytest.raises(CompileError, match="B1 would hold 380"):
        compile_protocol(StructuredProtocol(instrument=steps), _layout(wells), platform)
