"""Each head pipettes with its own pipette: a small volume no longer puts the whole run on a p20.

On the OT-2 a run with a volume under 20 µL used to mount the p20 pair for everything
(every 300 µL wash fill in 15 trips).  Now the quickest set that takes every volume is
mounted: a p300 multi beside a p20 single when the small volumes go well by well.
"""

from __future__ import annotations

import pytest

from plateflow.export import build_export
from plateflow.export.plan import load_export_platform, with_pipettes
from plateflow.model.commands import (
    Aspirate,
    CommandSequence,
    Install,
    ReservoirPosition,
    Select1Channel,
    SelectChannels,
)
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate

ROWS = "ABCDEFGH"


def _layout() -> PlateLayout:
    """Four full columns of one pooled sample, and two single sample wells (with more
    single wells two singles are quicker: tests/export/test_short_column_pipettes.py)."""
    wells = [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample="pool")
             for c in (1, 2, 3, 4) for r in ROWS]
    wells += [WellAssignment(well=f"{r}5", role=WellRole.SAMPLE, sample=f"S{i}")
              for i, r in enumerate(ROWS[:2])]
    return PlateLayout(wells=wells, name="columns and singles")


def _protocol(sample_ul: float) -> StructuredProtocol:
    wash = {"op": "wash", "repeats": 3, "volume_ul": 300}
    return StructuredProtocol.model_validate({"kit_title": "small volumes", "instrument": [
        {"op": "dispense", "reagent": "assay buffer", "volume_ul": 90},
        {"op": "dispense", "reagent": "sample", "from_layout": True, "volume_ul": sample_ul},
        {"op": "incubate", "duration_s": 1800}, wash,
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 100}]})


@pytest.mark.parametrize("sample_ul", [5, 10, 15])
def test_small_single_well_volumes_mount_a_p20_single_beside_the_p300_multi(sample_ul):
    result = build_export(_protocol(sample_ul), _layout(), "opentrons-ot2")
    assert result.plan.pipettes.label.startswith("p300 multi + p20 single")
    names = {a.pipette for a in result.lowered.actions if hasattr(a, "pipette")}
    assert names == {"p300_multi_gen2", "p20_single_gen2"}
    # The 300 µL wash fills of the full columns are one trip of the p300 multi each.
    column_fills = [c for c in result.plan.sequence.commands
                    if c.op == "DISPENSE" and c.step == 3 and c.dest.kind == "plate"
                    and len(c.dest.wells) == 8]
    assert column_fills and {c.volume_ul for c in column_fills} == {300}
    # The small volumes go to the p20 single, never below its 1 µL minimum.
    small = [a for a in result.lowered.actions
             if type(a).__name__ == "Dispense" and a.step == 1]
    assert small and {a.pipette for a in small} == {"p20_single_gen2"}


def test_the_quickest_set_that_takes_every_volume_is_mounted(variant):
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="pool")
                                for c in range(1, 13) for r in ROWS])
    chosen = build_export(_protocol(10), layout, "opentrons-ot2").plan
    # The same robot without the mixed set: the p20 pair does everything, more slowly.
    sets = load_export_platform("opentrons-ot2").backend.pipette_sets
    pairs = [s.model_dump() for s in sets if "+" not in s.label]
    path = variant("opentrons-ot2", "ot2-pairs-only", **{"backend.pipette_sets": pairs})
    pair = build_export(_protocol(10), layout, path).plan
    assert pair.pipettes.label.startswith("p20 GEN2 pair")
    assert chosen.pipettes.label.startswith("p300 multi + p20 single")
    assert chosen.simulation.estimated_time_s < pair.simulation.estimated_time_s
    assert len(chosen.sequence.commands) < len(pair.sequence.commands)


def test_the_flex_takes_its_50_ul_single_for_volumes_under_5_ul():
    result = build_export(_protocol(2), _layout(), "opentrons-flex")
    assert "flex_1channel_50" in result.script and "flex_8channel_1000" in result.script


def test_the_simulator_holds_each_head_to_its_own_tips():
    base = load_export_platform("opentrons-ot2")
    mixed = next(s for s in base.backend.pipette_sets if "p20 single" in s.label)
    platform = with_pipettes(base, mixed)
    draw = Aspirate(source=ReservoirPosition(position=2), volume_ul=50)
    on_single = CommandSequence(platform=platform.id, reservoirs={2: "buffer"}, commands=[
        Select1Channel(), Install(tips=[0]), draw])
    result = simulate(on_single, platform)
    assert not result.ok and "20 µL tip" in result.rejection.reason
    on_multi = CommandSequence(platform=platform.id, reservoirs={2: "buffer"}, commands=[
        SelectChannels(channels=8), Install(tips=list(range(8))), draw])
    assert simulate(on_multi, platform).ok


@pytest.mark.robots
@pytest.mark.parametrize(("platform_id", "sample_ul"), [("opentrons-ot2", 10),
                                                         ("opentrons-flex", 2)])
def test_a_mixed_pipette_pair_runs_on_the_opentrons_simulator(platform_id, sample_ul):
    result = build_export(_protocol(sample_ul), _layout(), platform_id, verify=True)
    assert "+" in result.plan.pipettes.label
    assert result.replay is not None and result.replay.differences == []
