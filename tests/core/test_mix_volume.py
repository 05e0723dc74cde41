"""A pipette mix whose volume the text leaves out draws part of what the wells hold
(``mix_fraction`` of export/liquid_handling.yaml), never all of it: drawing the whole well
pulls air at each stroke and foams (review24 finding 3); a stated volume is kept."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.commands import Mix
from plateflow.model.handling import mix_fraction
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol

LAYOUT = PlateLayout(wells=[WellAssignment(well=f"{r}1", role=WellRole.SAMPLE, sample="s")
                            for r in "ABCDEFGH"])


def mixes(stated: float | None, platform: str = "bioforge") -> list[float]:
    second = {"op": "dispense", "reagent": "working reagent", "volume_ul": 200,
              "mix_cycles": 3}
    if stated is not None:
        second["mix_volume_ul"] = stated
    protocol = StructuredProtocol.model_validate({"kit_title": "mix", "instrument": [
        {"op": "dispense", "reagent": "buffer", "volume_ul": 10}, second]})
    sequence = compile_protocol(protocol, LAYOUT, load_platform(platform))
    return [c.volume_ul for c in sequence.commands if isinstance(c, Mix)]


@pytest.mark.parametrize("platform", ["bioforge", "opentrons-ot2", "pylabrobot-starlet"])
def test_an_unstated_mix_draws_part_of_the_well(platform):
    volumes = mixes(None, platform)
    assert volumes and all(v == pytest.approx(210 * mix_fraction()) for v in volumes)
    assert all(v < 210 for v in volumes)


def test_a_stated_mix_volume_is_kept():
    assert set(mixes(40)) == {40}
