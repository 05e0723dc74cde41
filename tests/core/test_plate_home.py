"""The plate's home for a run: on the OT-2's heater-shaker when the run shakes."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.compile.home import plate_home, shaken
from plateflow.model.commands import SlotRef, Trans
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate

SHAKER = SlotRef(deck="main", slot="shaker")
ADD = {"op": "dispense", "reagent": "conjugate", "volume_ul": 100}
WASH = {"op": "wash", "repeats": 2, "volume_ul": 250}
READ = {"op": "read", "wavelength_nm": 450}


def protocol(*steps: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"instrument": list(steps)})


LAYOUT = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample="pool")
                            for r in "ABCDEFGH" for c in (1, 2)])

SHAKEN = [
    {"op": "shake", "duration_s": 300, "speed_rpm": 600},
    {"op": "incubate", "duration_s": 1800, "shake_rpm": 500},
    {"op": "incubate", "duration_s": 3600, "temperature_c": 37, "shake_rpm": 700},
]


@pytest.mark.parametrize("step", SHAKEN, ids=["shake", "rt-shaken", "37C-shaken"])
def test_a_run_that_shakes_keeps_the_plate_on_the_heater_shaker(step):
    ot2 = load_platform("opentrons-ot2")
    run = protocol(ADD, step, WASH, READ)
    platform = plate_home(run, ot2)
    assert platform.home == SHAKER
    # The user picks the plate up there for the bench read: no move onto slot 2 first.
    assert SHAKER in platform.handlers.plate_transporter.exchange
    sequence = compile_protocol(run, LAYOUT, platform)
    result = simulate(sequence, platform)
    assert result.ok, result.rejection and result.rejection.message()
    # Pipetting, shaking and washing all happen on the module: the only moves are the read's.
    moves = [c for c in sequence.commands if isinstance(c, Trans)]
    assert all(c.step == 3 for c in moves)
    assert not any(c.op == "TRANS" and c.dest == SlotRef(deck="main", slot="sample_plate")
                   for c in sequence.commands)
    # Said once, where the listing and the review show assumptions: the plate's place.
    said = [a for a in sequence.assumptions if a.parameter == "plate_home"]
    assert len(said) == 1 and "Heater-Shaker" in said[0].message
    assert not any(a.parameter == "plate_home" for a in compile_protocol(run, LAYOUT, ot2)
                   .assumptions)


@pytest.mark.parametrize("steps", [
    (ADD, {"op": "incubate", "duration_s": 1800}, READ),
    (ADD, {"op": "incubate", "duration_s": 1800, "temperature_c": 37}, READ),
    (ADD, {"op": "incubate", "duration_s": 7200, "temperature_c": 37, "shake_rpm": 300,
           "atmosphere": "5% CO2"}),
], ids=["room", "heated-unshaken", "co2-incubator"])
def test_a_run_without_shaking_on_the_deck_keeps_the_platform_home(steps):
    run = protocol(*steps)
    assert not shaken(run)
    ot2 = load_platform("opentrons-ot2")
    assert plate_home(run, ot2) is ot2


def test_a_platform_without_the_walk_away_setting_keeps_its_home():
    run = protocol(ADD, SHAKEN[1], READ)
    for name in ("opentrons-flex", "bioforge"):
        platform = load_platform(name)
        assert plate_home(run, platform) is platform


def test_a_sequence_tells_which_home_it_was_compiled_for():
    from plateflow.compile.home import home_of

    ot2 = load_platform("opentrons-ot2")
    run = protocol(ADD, SHAKEN[1], WASH, READ)
    on_shaker = compile_protocol(run, LAYOUT, plate_home(run, ot2))
    assert home_of(on_shaker, ot2).home == SHAKER
    assert simulate(on_shaker, home_of(on_shaker, ot2)).ok
    # Compiled on the file as it is: the plate is moved onto the shaker, home stays slot 2.
    moved = compile_protocol(run, LAYOUT, ot2)
    assert home_of(moved, ot2) is ot2
    assert simulate(moved, ot2).ok


@pytest.mark.parametrize(("celsius", "in_place"), [(37, True), (45, True), (4, False)])
def test_a_heated_incubation_runs_on_the_heater_shaker_the_plate_lives_on(celsius, in_place):
    ot2 = load_platform("opentrons-ot2")
    run = protocol(ADD, SHAKEN[1], WASH, ADD | {"reagent": "detector"},
                   {"op": "incubate", "duration_s": 1800, "temperature_c": celsius}, READ)
    platform = plate_home(run, ot2)
    sequence = compile_protocol(run, LAYOUT, platform)
    assert simulate(sequence, platform).ok
    to_module = [c for c in sequence.commands if isinstance(c, Trans) and c.step == 4]
    said = [a for a in sequence.assumptions if a.step == 4 and "heated without shaking" in
            a.message]
    # Within the Heater-Shaker's 37-95 °C it heats where the plate stands; 4 °C needs the
    # temperature module, so the plate goes there and back (moves by hand on the OT-2).
    assert (not to_module and len(said) == 1) if in_place else (len(to_module) == 2
                                                               and not said)
    assert any(c.op == "TEMPPLATE_ON" and c.step == 4 for c in sequence.commands)
