"""The compiler gives a reagent larger than one reservoir position the positions it needs.

The reference robot's troughs hold 60 mL and keep 2 mL; a 384-well plate filled twice at
100 µL draws 76.8 mL of one buffer.  That used to be refused; a second trough is what an
engineer loads.  Only when no position is free does the old refusal stay, saying so.
"""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.errors import CompileError
from plateflow.model.commands import Aspirate, ReservoirPosition
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole, default_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate


def protocol(*steps: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "channels", "instrument": list(steps)})


def twice(volume: float = 100) -> list[dict]:
    return [{"op": "dispense", "reagent": "assay buffer", "volume_ul": volume},
            {"op": "incubate", "duration_s": 600},
            {"op": "wash", "volume_ul": 100},
            {"op": "dispense", "reagent": "assay buffer", "volume_ul": volume}]


def draws(sequence) -> list[int]:
    return [c.source.position for c in sequence.commands
            if isinstance(c, Aspirate) and isinstance(c.source, ReservoirPosition)]


def test_the_reference_robot_spreads_a_76_ml_buffer_over_two_troughs():
    platform = load_platform("bioforge")
    sequence = compile_protocol(protocol(*twice()), default_layout(384), platform)
    buffer = [p for p, liquid in sequence.reservoirs.items() if liquid == "assay buffer"]
    assert buffer == [2, 3]
    order = [p for p in draws(sequence) if p in buffer]
    assert order == sorted(order)  # the first trough serves the first draws, then the next
    loads = {load.position: load for load in simulate(sequence, platform)
             .bill_of_materials.reservoirs}
    assert loads[2].load_ul <= 60000 and loads[3].load_ul <= 60000
    assert loads[2].drawn_ul + loads[3].drawn_ul == pytest.approx(2 * 100 * 384)
    note = next(a for a in sequence.assumptions if a.parameter == "channels")
    assert "positions 2 and 3" in note.message and "76.8 mL" in note.message


def test_a_reagent_that_fits_one_position_keeps_one():
    sequence = compile_protocol(protocol(*twice()), default_layout(96), load_platform("bioforge"))
    assert [p for p, v in sequence.reservoirs.items() if v == "assay buffer"] == [2]
    assert not [a for a in sequence.assumptions if a.parameter == "channels"]


def test_with_no_free_position_the_reference_robot_still_refuses_in_one_line():
    small = [{"op": "dispense", "reagent": f"additive {n}", "volume_ul": 1, "target": ["A1"]}
             for n in range(1, 14)]  # 13 of the 14 reagent troughs
    with pytest.raises(CompileError) as caught:
        compile_protocol(protocol(*small, *twice(90)), default_layout(384),
                         load_platform("bioforge"))
    message = str(caught.value)
    assert "\n" not in message and "no free position is left" in message
    assert "assay buffer" in message and "fewer reagents" in message


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex"])
def test_robots_reserve_the_second_column_before_layout_liquids_take_the_troughs(platform_id):
    # Forty-eight standards and samples, more than the tubes: the reagents' second columns
    # come first, the layout's liquids take what is left.
    steps = [{"op": "dispense", "reagent": "sample", "from_layout": True, "volume_ul": 100},
             {"op": "incubate", "duration_s": 3600},
             {"op": "wash", "volume_ul": 300},
             {"op": "dispense", "reagent": "conjugate", "volume_ul": 200}]
    platform = load_platform(platform_id)
    wells = [WellAssignment(well=f"{r}{c}", role=WellRole.CALIBRANT, level=i + 1)
             for i, r in enumerate("ABCDEFGH") for c in (1, 2)]
    wells += [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample=f"S{c}{r}")
              for c in range(3, 13) for r in "ABCDEFGH"]
    sequence = compile_protocol(protocol(*steps), PlateLayout(wells=wells), platform)
    conjugate = [p for p, liquid in sequence.reservoirs.items() if liquid == "conjugate"]
    assert len(conjugate) == 2
    assert simulate(sequence, platform).ok
