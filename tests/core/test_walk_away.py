"""Walk-away: room-temperature incubations stay on the deck, overnight ones are covered,
heated ones covered or, on a robot where a lid costs two pauses of its own (the OT-2, the
plate on its Heater-Shaker), said to be open; moved by hand anyway, covered at those moves.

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


@pytest.mark.parametrize(("celsius", "shake"), [(37, 500), (45, 300)])
def test_a_heated_incubation_on_the_ot2_stays_open_and_says_what_it_costs(celsius, shake):
    # on the Heater-Shaker the plate lives on, no move by hand: each lid would be two pauses
    # of its own on a robot without a gripper, so the line says so instead
    platform = load_platform("opentrons-ot2")
    sequence = compile_protocol(incubation(duration_s=5400, temperature_c=celsius,
                                           shake_rpm=shake), LAYOUT, platform)
    assert "CAP_CLOSE" not in ops(sequence, 1)
    said = [a.message for a in sequence.assumptions if "stays uncovered" in a.message]
    assert len(said) == 1 and f"{celsius} °C" in said[0] and "two pauses" in said[0]
    assert "90 min" in said[0]
    assert simulate(sequence, platform).ok


@pytest.mark.parametrize("celsius", [30, 37, 42])
def test_a_heated_incubation_moved_by_hand_on_the_ot2_is_covered_at_those_moves(celsius):
    # onto the temperature module and back by hand: the lid rides on those two stops
    platform = load_platform("opentrons-ot2")
    sequence = compile_protocol(incubation(duration_s=5400, temperature_c=celsius), LAYOUT,
                                platform)
    assert "CAP_CLOSE" in ops(sequence, 1)
    said = [a.message for a in sequence.assumptions if a.parameter == "covered"]
    assert len(said) == 1 and f"{celsius} °C" in said[0]
    assert "at the stops the run makes anyway" in said[0]
    assert not any("stays uncovered" in a.message for a in sequence.assumptions)
    assert simulate(sequence, platform).ok


@pytest.mark.parametrize("incubate", [{"temperature_c": 25}, {"temperature_c": 37,
                                                               "covered": True},
                                      {"temperature_c": 37, "covered": False}])
def test_no_heated_note_at_room_temperature_or_where_the_text_says_about_the_lid(incubate):
    platform = load_platform("opentrons-ot2")
    sequence = compile_protocol(incubation(duration_s=3600, **incubate), LAYOUT, platform)
    assert not any("stays uncovered" in a.message for a in sequence.assumptions)
    assert ("CAP_CLOSE" in ops(sequence, 1)) == bool(incubate.get("covered"))


@pytest.mark.parametrize("where", ["opentrons-flex", "opentrons-ot2 with lids"])
def test_a_platform_whose_table_says_lid_covers_a_heated_incubation(where):
    # the Flex: its gripper puts the lid on and takes it off, no pause for the user
    platform = load_platform(where.split()[0])
    if where.endswith("with lids"):
        walk = platform.walk_away.model_copy(update={"heated_cover": "lid"})
        platform = platform.model_copy(update={"walk_away": walk})
    sequence = compile_protocol(incubation(duration_s=3600, temperature_c=37), LAYOUT,
                                platform)
    assert "CAP_CLOSE" in ops(sequence, 1)
    assert any("at least 30 °C: against evaporation" in a.message
               for a in sequence.assumptions)
    assert simulate(sequence, platform).ok
