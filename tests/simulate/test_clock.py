"""The plan's clock times each aspirate and dispense at the rates the exported script sets.

One table (``export/liquid_handling.yaml``, read through ``plateflow.model.handling``)
gives the lowering its liquid kinds and the scripts their flow rates; the run clock
(``plateflow.simulate.clock``) divides each volume by the same rates, so a slow emptying
over cells or a viscous reagent takes the plan as long as it takes the robot.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.compile import rules
from plateflow.export import actions as act
from plateflow.export.lowering import lower
from plateflow.export.plan import prepare
from plateflow.model.commands import Aspirate, CommandSequence, ReservoirPosition, SelectChannels
from plateflow.model.handling import REMOVE_RULES, handling_table
from plateflow.model.layout import default_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate.clock import Clock, command_times
from plateflow.validate.time_limits import check_time_limits


def _protocol(*steps: dict, cells: bool = False) -> StructuredProtocol:
    starts = [{"liquid": "medium", "volume_ul": 100, "on": "cells", "how": "seeded",
               "target": "all"}] if cells else []
    return StructuredProtocol.model_validate({"plate_start": starts, "instrument": list(steps)})


CELLS = _protocol({"op": "remove"}, {"op": "dispense", "reagent": "MTT solution",
                                     "volume_ul": 100}, cells=True)
VISCOUS = _protocol({"op": "dispense", "reagent": "glycerol stop buffer", "volume_ul": 150},
                    {"op": "read", "wavelength_nm": 450})
WASHED = _protocol({"op": "dispense", "reagent": "sample diluent", "volume_ul": 100},
                   {"op": "wash", "repeats": 2, "volume_ul": 300, "reagent": "PBST"},
                   {"op": "dispense", "reagent": "detergent lysis buffer", "volume_ul": 50})


def test_the_remove_rules_are_the_compilers():
    assert set(REMOVE_RULES) == {rules.REMOVE, rules.WASH}


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
@pytest.mark.parametrize("protocol", [CELLS, WASHED], ids=["cells", "wash"])
def test_each_liquid_command_is_timed_at_the_kind_the_script_sets(platform_id, protocol):
    plan = prepare(protocol, default_layout(), platform_id)
    lowered, _ = lower(plan)
    scripted = [a.kind for a in lowered.actions if isinstance(a, act.Aspirate | act.Dispense)]
    clock = Clock(plan.platform, plan.sequence)
    timed = []
    for command in plan.sequence.commands:
        clock.seconds(command)
        if command.op in ("ASPIRATE", "DISPENSE"):
            timed.append(clock.kind)
    assert timed == scripted
    assert len(set(timed)) > 1  # the runs mix kinds: the comparison can fail


def _fixed(sequence, platform) -> float:
    durations = platform.durations_s
    return sum(durations.get(c.op, 0.0) for c in sequence.commands)


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
def test_the_liquid_time_is_each_volume_at_its_kinds_rate(platform_id):
    plan = prepare(VISCOUS, default_layout(), platform_id)
    table = handling_table()
    viscous = table.of("viscous")
    expected = _fixed(plan.sequence, plan.platform)
    heads = {h.channels: h for h in plan.platform.handlers.liquid_handler.heads}
    channels = 0
    for command in plan.sequence.commands:
        channels = getattr(command, "channels", {"SELECT_1_CHANNEL": 1}.get(command.op,
                                                                            channels))
        if command.op in ("ASPIRATE", "DISPENSE"):
            aspirate, dispense = heads[channels].flow_ul_s
            rate = (aspirate * viscous.aspirate_rate if command.op == "ASPIRATE"
                    else dispense * viscous.dispense_rate)
            expected += command.volume_ul / rate
    assert plan.simulation.estimated_time_s == pytest.approx(expected)
    assert command_times(plan.sequence, plan.platform)[-1][1] == pytest.approx(expected)


def test_an_ot2_p300_empties_cells_at_a_fifth_of_its_rate():
    plan = prepare(CELLS, default_layout(), "opentrons-ot2")
    clock = Clock(plan.platform, plan.sequence)
    base = plan.platform.durations_s["ASPIRATE"]
    seconds = []
    for command in plan.sequence.commands:
        took = clock.seconds(command)
        if command.op == "ASPIRATE" and command.source.kind == "plate":
            seconds.append(took)
    # 100 µL and the over-aspiration margin (air once the well is empty) at 0.2 x 94 µL/s
    # (p300 multi GEN2, opentrons 8.8 default)
    air = handling_table().air_ul("emptying_cells", 100, 300)
    assert air > 0
    assert seconds and all(s == pytest.approx(base + (100 + air) / (0.2 * 94.0))
                           for s in seconds)


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
@pytest.mark.parametrize("protocol", [CELLS, WASHED], ids=["cells", "wash"])
def test_the_clock_times_the_volume_and_air_the_script_moves(platform_id, protocol):
    """Each aspirate and dispense takes the plan (volume + over-aspirated air) / (the rate
    of the kind the script sets): the emptying margin and the slow dispense onto cells
    cost the plan what they cost the robot."""
    plan = prepare(protocol, default_layout(), platform_id)
    lowered, _ = lower(plan)
    moved = [(a.volume_ul + a.air_ul, a.kind, isinstance(a, act.Aspirate))
             for a in lowered.actions if isinstance(a, act.Aspirate | act.Dispense)]
    assert any(a.air_ul for a in lowered.actions if isinstance(a, act.Aspirate))
    table = handling_table()
    clock = Clock(plan.platform, plan.sequence)
    durations = plan.platform.durations_s
    got, want = [], []
    for command in plan.sequence.commands:
        took = clock.seconds(command)
        if command.op in ("ASPIRATE", "DISPENSE"):
            volume, kind, aspirate = moved[len(got)]
            # the kind's fraction of the head's rate, never above its ceiling (over cells)
            rates = table.of(kind).ul_s(*clock.head.flow_ul_s)
            rate = rates[0] if aspirate else rates[1]
            got.append(took)
            want.append(pytest.approx(durations[command.op] + volume / rate))
    assert got == want


def test_a_platform_without_pipettes_keeps_its_fixed_durations():
    platform = load_platform("bioforge")
    from plateflow.compile import compile_protocol
    from plateflow.simulate import simulate

    sequence = compile_protocol(VISCOUS, default_layout(), platform)
    assert simulate(sequence, platform).estimated_time_s == pytest.approx(
        _fixed(sequence, platform))
    # command_times counts the fixed durations itself there (no Clock call per command):
    # each command ends where the simulator's clock ends it, to the last bit.
    times = command_times(sequence, platform)
    assert times[-1][1] == simulate(sequence, platform).estimated_time_s
    clock, now = Clock(platform, sequence), 0.0
    for command, (start, end) in zip(sequence.commands, times, strict=True):
        assert start == now
        now += getattr(command, "seconds", 0.0) if command.op == "WAIT" else 0.0
        now += clock.seconds(command)
        assert end == now


def test_a_read_limit_is_judged_on_the_robots_own_pace():
    """A viscous stop buffer goes in at 0.3 of the pipette's rate: a limit the fixed
    durations would meet is missed, and said so."""
    plan = prepare(VISCOUS, default_layout(), "opentrons-ot2")
    times = command_times(plan.sequence, plan.platform)
    commands = plan.sequence.commands
    first = next(i for i, c in enumerate(commands) if c.op == "DISPENSE")
    read = max(i for i, c in enumerate(commands) if c.op == "ANALYZER_START")
    durations = plan.platform.durations_s
    fixed = sum(durations.get(c.op, 0.0) for c in commands[first:read + 1])
    real = times[read][1] - times[first][0]
    assert real > fixed + 60  # the liquid's time is minutes, not noise
    limit = (fixed + real) / 2
    protocol = VISCOUS.model_copy(deep=True)
    protocol.instrument[1].within_s = limit
    findings = check_time_limits(protocol, plan.sequence, plan.platform)
    assert len(findings) == 1 and findings[0].severity == "error"


_WORDS = ["serum", "glycerol", "wash", "PBST", "triton", "lysis", "buffer", "TMB", "stop",
          "antibody", "sucrose", "medium"]


@settings(max_examples=40, deadline=None)
@given(volume=st.floats(min_value=1, max_value=300),
       words=st.lists(st.sampled_from(_WORDS), min_size=1, max_size=3))
def test_a_source_liquid_is_timed_at_the_kind_its_name_gives(volume, words):
    platform = _OT2.platform
    name = " ".join(words)
    sequence = CommandSequence(platform=platform.id, plate_size=96, commands=[],
                               reservoirs={2: name})
    clock = Clock(platform, sequence)
    clock.seconds(SelectChannels(step=0, rule=rules.WELL_GROUPING, channels=8))
    took = clock.seconds(Aspirate(step=0, rule=rules.DISPENSE,
                                  source=ReservoirPosition(position=2), volume_ul=volume))
    table = handling_table()
    rate = table.of(table.kind_of(name)).aspirate_rate * 94.0  # the p300 multi GEN2
    assert took == pytest.approx(platform.durations_s["ASPIRATE"] + volume / rate)
    assert clock.kind == table.kind_of(name)


_OT2 = prepare(VISCOUS, default_layout(), "opentrons-ot2")


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
def test_every_bundled_pipette_has_its_flow_rates(platform_id):
    platform = load_platform(platform_id)
    table = handling_table()
    for pipettes in platform.backend.pipette_sets:
        for spec in pipettes.pipettes:
            flow = table.flow_of(platform.backend.kind, spec.name)
            assert flow is not None and min(flow) > 0, spec.name
