"""Walk-away: room-temperature incubations stay on the deck, overnight ones are covered.

Both are platform data (``walk_away:``): on for the robots, off on the reference robot,
whose Fig. 5 incubation goes to the heating plate at 20 °C (tests/core/test_fig5.py).
"""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate

LAYOUT = PlateLayout(wells=[WellAssignment(well=f"{r}1", role=WellRole.SAMPLE, sample="s")
                            for r in "ABCDEFGH"])


def incubation(**incubate: object) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "walk-away", "instrument": [
        {"op": "dispense", "reagent": "antibody", "volume_ul": 100},
        {"op": "incubate", **incubate},
        {"op": "dispense", "reagent": "substrate", "volume_ul": 50}]})


def ops(sequence, step: int) -> list[str]:
    return [c.op for c in sequence.commands if c.step == step]


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
@pytest.mark.parametrize("celsius", [20, 22.5, 25])
def test_a_room_temperature_incubation_stays_on_the_deck(platform_id, celsius):
    platform = load_platform(platform_id)
    sequence = compile_protocol(incubation(duration_s=3600, temperature_c=celsius), LAYOUT,
                                platform)
    assert ops(sequence, 1) == ["WAIT"]
    assert any("stays on the deck" in a.message for a in sequence.assumptions)
    assert simulate(sequence, platform).ok


def test_a_warm_incubation_still_uses_the_module():
    platform = load_platform("opentrons-ot2")
    sequence = compile_protocol(incubation(duration_s=3600, temperature_c=37), LAYOUT,
                                platform)
    assert "TEMPPLATE_ON" in ops(sequence, 1) and "TRANS" in ops(sequence, 1)


def test_the_reference_robot_keeps_the_papers_heating_plate_at_20_c(bioforge):
    sequence = compile_protocol(incubation(duration_s=3600, temperature_c=20), LAYOUT,
                                bioforge)
    assert "TEMPPLATE_ON" in ops(sequence, 1)


@pytest.mark.parametrize("hours", [8, 12, 16])
def test_an_overnight_incubation_is_covered_when_the_text_says_nothing(hours):
    platform = load_platform("opentrons-ot2")
    sequence = compile_protocol(incubation(duration_s=hours * 3600, temperature_c=4),
                                LAYOUT, platform)
    assert "CAP_CLOSE" in ops(sequence, 1)
    assert any("against evaporation" in a.message for a in sequence.assumptions)
    assert simulate(sequence, platform).ok


def test_a_short_incubation_or_an_uncovered_one_is_left_open():
    platform = load_platform("opentrons-ot2")
    short = compile_protocol(incubation(duration_s=1800, temperature_c=4), LAYOUT, platform)
    assert "CAP_CLOSE" not in ops(short, 1)
    said = compile_protocol(incubation(duration_s=16 * 3600, temperature_c=4, covered=False),
                            LAYOUT, platform)
    assert "CAP_CLOSE" not in ops(said, 1)
