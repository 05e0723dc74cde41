"""A wash buffer refill (or a waste emptying) never leaves emptied wells waiting.

The wash reservoir (OT-2 and Flex 290 mL, STARlet 200 mL) runs low in long washes: ten
cycles of 300 µL over a full plate draw 288 mL, two washes of five 350 µL cycles with only
an addition between them 336 mL.  The incubation before a wash is the first place a top-up
goes; where that cannot spare the stretch, the stop goes to the last moment before the
wash runs dry where every well of the wash holds liquid (the wash's start, or a cycle's
last fill before its emptying), never between an emptying and the next fill.
"""

from __future__ import annotations

import pytest

from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.model.layout import default_layout
from plateflow.model.protocol import StructuredProtocol

PLATFORMS = ["opentrons-ot2", "opentrons-flex", "pylabrobot-starlet"]


def protocol(*steps: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "washes", "instrument": list(steps)})


def wash(volume: float, cycles: int, reagent: str = "wash buffer") -> dict:
    return {"op": "wash", "reagent": reagent, "volume_ul": volume, "repeats": cycles}


def add(reagent: str, volume: float = 100) -> dict:
    return {"op": "dispense", "reagent": reagent, "volume_ul": volume}


def incubate(seconds: int = 1800) -> dict:
    return {"op": "incubate", "duration_s": seconds}


def finish() -> list[dict]:
    return [add("TMB substrate"), incubate(900), add("stop solution", 50),
            {"op": "read", "mode": "absorbance", "wavelength_nm": 450}]


CASES = {  # name -> protocol: each draws more wash buffer between incubations than a fill
    "one long wash, 10 x 300 µL": lambda: protocol(
        add("capture antibody"), incubate(), wash(300, 10), *finish()),
    "wash, add, wash: 2 x 5 x 350 µL": lambda: protocol(
        add("sample diluent"), incubate(), wash(350, 5), add("blocking buffer", 200),
        wash(350, 5), *finish()),
    "three washes of 6 x 330 µL, no incubation between two": lambda: protocol(
        add("coating buffer"), incubate(), wash(330, 6, "PBS-T"), add("detection mix"),
        incubate(), wash(330, 6, "PBS-T"), add("streptavidin-HRP"), wash(330, 6, "PBS-T"),
        *finish()),
}


def wash_stops(result) -> list[tuple[int, str, set[str], set[str]]]:
    """(step, message, wells the step's wash fills, wells holding liquid) at every pause
    inside a wash step."""
    steps = result.plan.protocol.instrument
    fills: dict[int, set[str]] = {}
    for a in result.lowered.actions:
        if isinstance(a, act.Dispense) and a.labware == "plate" and a.step is not None \
                and steps[a.step].op == "wash":
            fills.setdefault(a.step, set()).update(a.wells)
    holding: set[str] = set()
    stops = []
    for a in result.lowered.actions:
        if isinstance(a, act.Pause) and a.step is not None and steps[a.step].op == "wash":
            stops.append((a.step, a.message, fills.get(a.step, set()), set(holding)))
        elif isinstance(a, act.Dispense) and a.labware == "plate":
            holding.update(a.wells)
        elif isinstance(a, act.Aspirate) and a.labware == "plate":
            holding.difference_update(a.wells)
    return stops


@pytest.mark.parametrize("platform_id", PLATFORMS)
@pytest.mark.parametrize("case", sorted(CASES))
def test_a_wash_buffer_refill_never_stands_while_wells_are_empty(platform_id, case):
    result = build_export(CASES[case](), default_layout(), platform_id)
    refills = [p for p in result.lowered.pauses if p.startswith(("Refill wash", "Empty the"))]
    assert refills, "the case should need a wash refill or a waste emptying"
    for step, message, wells, holding in wash_stops(result):
        if not message.startswith(("Refill wash", "Empty the")):
            continue
        dry = sorted(wells - holding)
        assert not dry, f"step {step + 1}: {message!r} while {dry[:4]} stand empty"
        if message.endswith("now, ahead of the wash or timed development that follows."):
            pytest.fail(f"step {step + 1}: a stop inside the wash says it comes ahead of it")


@pytest.mark.parametrize("platform_id", PLATFORMS)
def test_the_incubation_before_still_takes_a_top_up_that_spares_the_wash(platform_id):
    """Three washes of 5 x 350 µL, each after an incubation: each refill is a top-up at the
    incubation, none inside a wash."""
    run = protocol(add("coat"), incubate(), wash(350, 5), add("block"), incubate(),
                   wash(350, 5), add("conjugate"), incubate(), wash(350, 5), *finish())
    result = build_export(run, default_layout(), platform_id)
    steps = result.plan.protocol.instrument
    # (a refill may share its pause with a waste emptying: "Empty the liquid waste ... Then:
    # Refill wash reservoir A1 ...")
    refills = [a for a in result.lowered.actions if isinstance(a, act.Pause)
               and "Refill wash" in a.message]
    assert refills
    assert all(steps[a.step].op == "incubate" for a in refills)


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", PLATFORMS)
def test_the_robots_run_the_long_wash_with_the_same_ledger(platform_id):
    result = build_export(CASES["one long wash, 10 x 300 µL"](), default_layout(), platform_id,
                          verify=True)
    assert result.replay is not None and not result.replay.differences


def test_a_stop_left_between_an_emptying_and_the_next_fill_is_named_in_the_header():
    """A stop that cannot move (say a tip-rack swap the racks cannot spare) inside a wash
    while emptied wells wait: the header says which step and wells stand dry, since no
    clock of the plan counts the user's time; a stop at a soak point is not named."""
    from plateflow.export.plan import prepare
    from plateflow.export.resources import dry_stops, soak_points
    from plateflow.model import commands as cmd

    plan = prepare(CASES["one long wash, 10 x 300 µL"](), default_layout(), "opentrons-ot2")
    commands = plan.sequence.commands
    wash_step = next(i for i, s in enumerate(plan.protocol.instrument) if s.op == "wash")
    # The first fill of the wash's second cycle: the emptied wells of columns 2-12 wait.
    empties = [i for i, c in enumerate(commands) if c.step == wash_step
               and isinstance(c, cmd.Aspirate) and isinstance(c.source, cmd.PlateWells)]
    fill = next(i for i, c in enumerate(commands) if i > empties[0] and c.step == wash_step
                and isinstance(c, cmd.Dispense) and isinstance(c.dest, cmd.PlateWells)
                and i > max(j for j in empties if j < i))
    lines = dry_stops(plan, [(fill, ("tips", "p300_multi_gen2"))])
    assert len(lines) == 1
    assert lines[0].startswith(f"step {wash_step + 1} (wash): the robot stops to replace the "
                               "p300_multi_gen2 tip racks while ")
    assert "stand dry for as long as the pause takes" in lines[0] and "\n" not in lines[0]
    soak = [p for p in soak_points(plan) if commands[p].step == wash_step]
    assert len(soak) >= 10  # the wash's start and each cycle's last fill
    assert dry_stops(plan, [(soak[1], ("source", ("wash", "A1")))]) == []
