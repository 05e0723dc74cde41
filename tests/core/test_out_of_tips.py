"""A run that needs more tips than the robot holds says which ways take fewer.

The advice never names the tip policy already in use (review22 F9: "use tip policy
'per-liquid' or 'reuse'" under 'per-liquid'), names giving the layout's liquids by hand
where the robot dispenses them (each takes a tip of its own), and always splitting the run.
"""

from __future__ import annotations

import pytest

from plateflow.compile.compiler import compile_protocol
from plateflow.errors import CompileError
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol

_WELLS = [f"{r}{c}" for c in range(1, 11) for r in "ABCDEFGH"]
_LAYOUT = PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE, sample=f"S{i // 2}")
                             for i, w in enumerate(_WELLS)])  # 40 samples in duplicate


def _many_tips() -> StructuredProtocol:
    # 40 samples in duplicate (a tip each), then 16 reagents (8 tips each): 168 tips
    steps = [{"op": "dispense", "reagent": "sample", "volume_ul": 20, "target": "sample_like",
              "from_layout": True}]
    steps += [{"op": "dispense", "reagent": f"reagent {i}", "volume_ul": 20} for i in range(16)]
    return StructuredProtocol.model_validate({"kit_title": "tips", "instrument": steps})


@pytest.mark.parametrize("policy, advised, not_advised", [
    ("per-well", ["'per-liquid' or 'reuse'"], []),
    ("per-liquid", ["'reuse'"], ["'per-liquid' or"]),
    ("reuse", [], ["use tip policy"]),
])
def test_the_advice_names_only_thriftier_ways(policy, advised, not_advised):
    platform = load_platform("opentrons-ot2")
    one_rack = platform.model_copy(update={"tips": platform.tips.model_copy(update={"racks": 1})})
    with pytest.raises(CompileError) as refused:  # 96 tips for 168
        compile_protocol(_many_tips(), _LAYOUT, one_rack, tip_policy=policy, samples="robot")
    message = str(refused.value)
    assert "needs more than the" in message and "split the run" in message
    for words in advised:
        assert words in message
    for words in not_advised:
        assert words not in message
