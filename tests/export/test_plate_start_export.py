"""A seeded plate in the robot scripts: the starting liquid is loaded on the plate, and the
vendors' simulators' per-well ledgers agree with plateflow's from that start."""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.export import build_export
from plateflow.model.layout_io import read_layout
from plateflow.parse import parse_protocol

pytestmark = pytest.mark.robots

DATA = Path(__file__).resolve().parents[1] / "core" / "data" / "cell"


@pytest.mark.parametrize("platform", ["opentrons-ot2", "pylabrobot-starlet"])
def test_the_seeded_plate_is_the_scripts_starting_state(platform):
    protocol = parse_protocol((DATA / "mtt.txt").read_text(encoding="utf-8"))
    layout = read_layout(DATA / "mtt_layout.csv")
    result = build_export(protocol, layout, platform, verify=True)
    assert result.plan.sequence.preloaded_liquids["A1"] == "DMEM (on A549 cells)"
    assert result.replay.agrees, result.replay.differences[:3]
    script = result.script
    if platform == "opentrons-ot2":
        assert "start_1 = protocol.define_liquid('DMEM (on A549 cells)'" in script
        assert "plate['A1'].load_liquid(start_1, 100)" in script
        assert "sample plate: 100 µL DMEM (on A549 cells) in A1, A2" in script
    else:
        assert "'A1': 100," in script
