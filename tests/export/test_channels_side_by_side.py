"""A reagent's reservoir channels stand side by side.

The parser numbers reagents in order of first use (wash 1, then 2, 3, ...), so a reagent
that needs a second 15 mL column used to get the first column free after all others
(conjugate in A2 + A5, substrate in A3 + A6): the user pours one liquid into two columns
with other liquids between them.  Now the robot plan renumbers the troughs so each
reagent's columns are neighbours (A2 + A3), unless the text chose the positions itself.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from plateflow.errors import CompileError
from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.model.layout import default_layout
from plateflow.model.protocol import StructuredProtocol
from plateflow.parse.reservoirs import assign_reservoirs

OPENTRONS = ["opentrons-ot2", "opentrons-flex"]
COLUMN_UL = 15000


def parsed(*steps: dict, reservoirs: list[dict] | None = None) -> StructuredProtocol:
    """A protocol with the reservoir map the parser gives it (or ``reservoirs``)."""
    protocol = StructuredProtocol.model_validate({"kit_title": "side by side",
                                                  "instrument": list(steps)})
    if reservoirs is None:
        protocol.reservoirs = assign_reservoirs(protocol.instrument)
    else:
        protocol = StructuredProtocol.model_validate(
            {"kit_title": "side by side", "instrument": list(steps), "reservoirs": reservoirs})
    return protocol


def wash() -> dict:
    return {"op": "wash", "reagent": "wash buffer", "volume_ul": 300, "repeats": 3}


def add(reagent: str, volume: float, target: object = "all") -> dict:
    return {"op": "dispense", "reagent": reagent, "volume_ul": volume, "target": target}


def incubate(seconds: int = 1800) -> dict:
    return {"op": "incubate", "duration_s": seconds}


CASES = {  # name -> (protocol, {liquid: channels})
    "conjugate and substrate at 200 µL": (lambda: parsed(
        add("assay diluent", 50), incubate(), wash(), add("HRP conjugate", 200), incubate(),
        wash(), add("TMB substrate", 200), incubate(900), add("stop solution", 50)),
        {"HRP conjugate": 2, "TMB substrate": 2}),
    "blocking at 300 µL before a detection antibody at 150 µL": (lambda: parsed(
        add("capture antibody", 100), incubate(), wash(), add("blocking buffer", 300),
        incubate(), wash(), add("detection antibody", 150), incubate(), wash(),
        add("substrate", 100), incubate(900), add("stop", 50)),
        {"blocking buffer": 3, "detection antibody": 2}),
    "a small reagent between two large ones": (lambda: parsed(
        add("streptavidin-HRP", 180), incubate(), add("enhancer", 20), incubate(600), wash(),
        add("chemiluminescent substrate", 160), incubate(300)),
        {"streptavidin-HRP": 2, "chemiluminescent substrate": 2}),
}


def loads_by_liquid(result) -> dict[str, list]:
    out: dict[str, list] = {}
    for load in result.plan.simulation.bill_of_materials.reservoirs:
        out.setdefault(load.liquid, []).append(load)
    return out


def assert_side_by_side(result) -> None:
    backend = result.plan.backend
    for liquid, loads in loads_by_liquid(result).items():
        positions = sorted(load.position for load in loads)
        if len(positions) < 2:
            continue
        labware = {backend.position(p)[0] for p in positions}
        assert len(labware) == 1, f"{liquid}: channels in {labware}"
        assert positions == list(range(positions[0], positions[0] + len(positions))), \
            f"{liquid}: channels {[load.place for load in loads]} are not side by side"


@pytest.mark.parametrize("platform_id", OPENTRONS)
@pytest.mark.parametrize("case", sorted(CASES))
def test_a_reagents_channels_are_neighbours(platform_id, case):
    build, channels = CASES[case]
    result = build_export(build(), default_layout(), platform_id)
    loads = loads_by_liquid(result)
    for liquid, count in channels.items():
        assert len(loads[liquid]) == count, [load.place for load in loads[liquid]]
    assert_side_by_side(result)
    # The places the user reads (the BOM, the script header) say the same columns.
    for liquid in channels:
        places = [load.place for load in loads[liquid]]
        columns = [int(place.rsplit("A", 1)[1]) for place in places]
        assert columns == list(range(columns[0], columns[0] + len(columns)))
        for place in places:
            assert any(line.startswith(place) for line in result.loads()), place
    # A reagent that no longer stands where the structured mapping numbers it is said so.
    mapped = {item.reagent: item.reservoir for item in build().reservoirs}
    for liquid, held in loads.items():
        first = held[0].position
        said = [a.message for a in result.plan.sequence.assumptions
                if a.parameter == "reservoir" and f"{liquid} stands at position" in a.message]
        if liquid in mapped and mapped[liquid] != first:
            assert said == [said[0]] and f"position {first} on this robot, not " \
                f"{mapped[liquid]} as" in said[0]
        else:
            assert not said


@pytest.mark.parametrize("platform_id", OPENTRONS)
def test_positions_the_text_chose_are_kept(platform_id):
    """A map the user wrote (the conjugate in reservoir 6, the substrate in 3) is not
    renumbered: the conjugate's second channel is whatever trough is free."""
    steps = [add("HRP conjugate", 200), incubate(), wash(), add("TMB substrate", 200),
             incubate(900), add("stop solution", 50)]
    chosen = [{"reservoir": 1, "reagent": "wash buffer", "role": "wash"},
              {"reservoir": 6, "reagent": "HRP conjugate"},
              {"reservoir": 3, "reagent": "TMB substrate"},
              {"reservoir": 4, "reagent": "stop solution"}]
    for step, where in zip([steps[0], steps[3], steps[5]], [6, 3, 4], strict=True):
        step["reservoir"] = where
    result = build_export(parsed(*steps, reservoirs=chosen), default_layout(), platform_id)
    held = {liquid: {load.position for load in loads}
            for liquid, loads in loads_by_liquid(result).items()}
    assert 6 in held["HRP conjugate"] and 3 in held["TMB substrate"]
    assert held["stop solution"] == {4}


_REAGENT = st.tuples(st.integers(20, 300), st.integers(1, 12))


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(reagents=st.lists(_REAGENT, min_size=2, max_size=7),
       platform_id=st.sampled_from(OPENTRONS))
# a reagent of two channels before another of two: its estimate asked for a third channel
# past the next liquid's trough, which then stood apart (A2 + A5, A3 + A7)
@example(reagents=[(20, 1), (251, 12)], platform_id="opentrons-ot2")
def test_property_channels_side_by_side_never_overdrawn_no_pause_inside_an_addition(
        reagents, platform_id):
    steps: list[dict] = []
    for n, (volume, columns) in enumerate(reagents, 1):
        wells = [f"{r}{c}" for c in range(1, columns + 1) for r in "ABCDEFGH"]
        steps += [add(f"reagent {n}", volume, wells), incubate(600)]
    steps += [wash(), add("TMB substrate", 200), incubate(900), add("stop solution", 50)]
    try:
        result = build_export(parsed(*steps), default_layout(), platform_id)
    except CompileError as exc:  # a plate overfilled, or no trough left: one line
        assert "\n" not in str(exc) and str(exc).startswith("step ")
        return
    assert_side_by_side(result)
    for load in result.plan.simulation.bill_of_materials.reservoirs:
        if load.position != 1:  # the wash reservoir is refilled at pauses
            assert load.load_ul <= COLUMN_UL + 1e-6 or not load.place.startswith("reagent")
    steps_of = result.plan.protocol.instrument
    for index, step in enumerate(steps_of):
        if step.op != "dispense":
            continue
        at = [i for i, a in enumerate(result.lowered.actions)
              if isinstance(a, act.Dispense) and a.step == index and a.labware == "plate"]
        between = result.lowered.actions[at[0]:at[-1] + 1]
        assert not [a for a in between if isinstance(a, act.Pause | act.RefillSource)
                    and not (isinstance(a, act.RefillSource) and a.volume_ul == 0)]


@pytest.mark.parametrize("volume", [250, 300])
def test_the_reference_robot_leaves_room_beside_a_buffer_larger_than_a_trough(volume):
    """Three additions of blocking buffer draw over one 60 mL trough: its second trough
    comes right after its first, the reagents after it move up one and say so."""
    from plateflow.compile import compile_protocol
    from plateflow.model.platform import load_platform
    from plateflow.simulate import simulate

    block = add("blocking buffer", volume)
    run = parsed(block, incubate(), wash(), add("antibody", 100), incubate(), wash(), block,
                 incubate(), wash(), block, incubate(), add("stop", 50))
    platform = load_platform("bioforge")
    sequence = compile_protocol(run, default_layout(), platform)
    result = simulate(sequence, platform)
    assert result.ok
    held = {}
    for load in result.bill_of_materials.reservoirs:
        held.setdefault(load.liquid, []).append(load.position)
    assert held["blocking buffer"] == [2, 3]
    assert held["antibody"] == [4] and held["stop"] == [5]
    moved = [a.message for a in sequence.assumptions if a.parameter == "reservoir"]
    assert any("antibody stands at position 4, not 3" in m for m in moved)
    # The same run with the antibody placed by the text (reservoir 3) keeps it there.
    chosen = parsed(*[dict(s) for s in (block, incubate(), wash(), add("antibody", 100),
                                         incubate(), wash(), block, incubate(), wash(),
                                         block, incubate(), add("stop", 50))],
                    reservoirs=[{"reservoir": 1, "reagent": "wash buffer", "role": "wash"},
                                {"reservoir": 2, "reagent": "blocking buffer"},
                                {"reservoir": 3, "reagent": "antibody"},
                                {"reservoir": 6, "reagent": "stop"}])
    kept = compile_protocol(chosen, default_layout(), platform)
    assert kept.reservoirs[3] == "antibody" and kept.reservoirs[6] == "stop"
