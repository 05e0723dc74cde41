"""The liquid waste of the OT-2 and the Flex is emptied before it is brim-full: at most 250 mL
in its 290 mL reservoir (it spills when carried off, and emptying tips dispense at its top)."""

from __future__ import annotations

import pytest

from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.model.layout import default_layout
from plateflow.parse import parse_protocol

# 96 wells x 200 µL x 3 cycles x 4 washes = 230 mL of wash, plus 100 µL of medium and two
# 100 µL reagents emptied: past 250 mL of waste, within 290 mL
LONG = ("Cell wash\nThe plate holds adherent cells in 100 µL medium per well (seeded yesterday).\n"
        + "".join(f"Wash the cells 3 times with 200 µL PBS.\nAdd 100 µL of reagent {n} to each "
                  f"well and incubate 20 min at room temperature.\n" for n in range(1, 5)))


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex"])
def test_the_waste_is_emptied_before_250_ml(platform_id: str) -> None:
    result = build_export(parse_protocol(LONG), default_layout(), platform_id)
    waste = result.plan.backend.labware[result.plan.backend.waste_location()[0]]
    assert waste.fill_limit_ul == 250_000 and waste.well_capacity_ul == 290_000
    pauses = [a.message for a in result.lowered.actions if isinstance(a, act.Pause)]
    assert any("Empty the liquid waste" in m for m in pauses)
