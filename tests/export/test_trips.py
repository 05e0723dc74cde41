"""The user's trips to a robot without a gripper: one stop for requests that follow each other."""

from __future__ import annotations

import pytest
from full_plate import ROWS, full_plate_layout
from hypothesis import given
from hypothesis import strategies as st

from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.export.trips import merge_trips
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol


def pause(text: str) -> act.Pause:
    return act.Pause(step=0, rule="r", message=text)


def by_hand(target: str, text: str) -> act.MovePlate:
    return act.MovePlate(step=0, rule="r", target=target, gripper=False, message=text)


DELAY = act.Delay(step=0, rule="r", seconds=60)


def merged(*actions: act.Action, start: str = "2") -> act.Lowered:
    lowered = act.Lowered(actions=list(actions))
    merge_trips(lowered, start)
    return lowered


def test_a_chain_that_brings_the_plate_back_is_one_pause_naming_every_request_in_order():
    lowered = merged(DELAY, pause("Put the lid on the plate."),
                     by_hand("offdeck", "Take the plate off the robot."),
                     pause("Read the plate."), by_hand("2", "Put the plate back."), DELAY)
    assert lowered.pauses == ["Put the lid on the plate. Then: Take the plate off the robot. "
                              "Then: Read the plate. Then: Put the plate back."]
    assert not lowered.hand_moves
    assert [type(a) for a in lowered.actions] == [act.Delay, act.Pause, act.Delay]
    assert lowered.actions[1].unlatch == ""  # a deck slot: nothing to unlatch


def test_a_trip_from_a_module_opens_its_latch():
    lowered = merged(by_hand("offdeck", "Off."), by_hand("module:shaker", "Back."),
                     start="module:shaker")
    assert lowered.actions == [act.Pause(step=0, rule="r", message="Off. Then: Back.",
                                         unlatch="module:shaker")]


def test_a_chain_that_leaves_the_plate_elsewhere_keeps_its_move_and_its_pauses_ride_on_it():
    lowered = merged(pause("Lid on."), pause("Label the plate."),
                     by_hand("module:heating_plate", "Move the plate to the module."), DELAY)
    assert lowered.pauses == []
    assert lowered.hand_moves == ["Lid on. Then: Label the plate. Then: Move the plate to the "
                                  "module."]
    assert [type(a) for a in lowered.actions] == [act.MovePlate, act.Delay]


STOP = act.StopTemperature(step=0, rule="r", module="heating_plate")


def test_a_request_after_a_move_by_hand_is_done_at_the_moves_stop():
    lowered = merged(DELAY, by_hand("2", "Move the plate back."), STOP,
                     pause("Take the lid off the plate."), DELAY, start="module:heating_plate")
    # the module switched off between them does not split the stop: it follows it
    assert [type(a) for a in lowered.actions] == [act.Delay, act.MovePlate,
                                                  act.StopTemperature, act.Delay]
    assert lowered.hand_moves == ["Move the plate back. Then: Take the lid off the plate."]
    assert lowered.pauses == []


def test_a_latched_pause_stays_a_stop_of_its_own():
    latched = act.Pause(step=0, rule="r", message="Lift the plate.", unlatch="module:shaker")
    lowered = merged(latched, by_hand("module:heating_plate", "Move it."), DELAY)
    assert lowered.pauses == ["Lift the plate."] and lowered.hand_moves == ["Move it."]


def test_the_last_chain_keeps_its_move_back_to_the_deck_and_asks_the_rest_there():
    """The plate comes back from a module, then goes off the robot to a reader: the script's
    deck map keeps the move (the plate stands where it was pipetted), one stop for all."""
    lowered = merged(DELAY, by_hand("2", "Move the plate to slot 2."), STOP,
                     by_hand("offdeck", "Take the plate off the robot."),
                     pause("Take the lid off the plate."), pause("Read the plate."),
                     start="module:heating_plate")
    moves = [a for a in lowered.actions if isinstance(a, act.MovePlate)]
    assert [m.target for m in moves] == ["2"]
    assert lowered.hand_moves == ["Move the plate to slot 2. Then: Take the plate off the robot. "
                                  "Then: Take the lid off the plate. Then: Read the plate."]
    assert lowered.pauses == []


def test_requests_with_robot_work_between_them_stay_separate_stops():
    lowered = merged(by_hand("offdeck", "Off."), DELAY, by_hand("2", "Back."),
                     pause("Load the substrate."), DELAY, pause("Lid on."))
    # The plate stays off the deck while the robot waits, so both moves are in the script.
    # The load right after the move back is asked at that move's stop.
    assert lowered.hand_moves == ["Off.", "Back. Then: Load the substrate."]
    assert lowered.pauses == ["Lid on."]


def full_plate_elisa() -> tuple[StructuredProtocol, PlateLayout]:
    wash = {"op": "wash", "repeats": 3, "volume_ul": 300}
    protocol = StructuredProtocol.model_validate({"kit_title": "Shaken ELISA", "instrument": [
        {"op": "dispense", "reagent": "sample", "from_layout": True, "volume_ul": 100},
        {"op": "incubate", "duration_s": 3600, "temperature_c": 37, "shake_rpm": 500}, wash,
        {"op": "dispense", "reagent": "detection antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 1800, "shake_rpm": 400}, wash,
        {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 900, "dark": True},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 450}]})
    return protocol, full_plate_layout()


@pytest.fixture(scope="module")
def ot2():
    return build_export(*full_plate_elisa(), "opentrons-ot2")


def test_the_shaken_ot2_elisa_stays_on_the_heater_shaker_and_stops_only_where_needed(ot2):
    lowered = ot2.lowered
    assert not lowered.hand_moves  # two shaken incubations, no plate moved onto a module
    # Substrate loaded in the dark and the bench read need the user; the TMB develops
    # uncovered, since a cover by hand would stop the robot twice inside its timed 15 min.
    assert len(lowered.pauses) == 2
    assert lowered.pauses[0].startswith("Load TMB substrate")
    assert not any("opaque lid" in p or p == "Take the lid off the plate."
                   for p in lowered.pauses)
    assert "Read the plate on your plate reader" in lowered.pauses[1]
    script = ot2.script
    assert "plate = shaker_adapter.load_labware(" in script
    # Pipetting into the plate only latched; the user lifts it off unlatched at the read.
    read = script.index("Read the plate on your plate reader")
    assert script.rindex("shaker.open_labware_latch()", 0, read) > script.rindex(
        "shaker.close_labware_latch()", 0, read)
    assert "shaker.close_labware_latch()" in script[read:]
    assert "The run pauses 2 time(s) for the user" in script


def test_a_stored_plan_is_lowered_with_the_plate_home_it_was_compiled_for():
    from plateflow.compile import compile_protocol
    from plateflow.export.plan import plan_from_sequence, prepare
    from plateflow.model.platform import load_platform

    protocol, layout = full_plate_elisa()
    planned = prepare(protocol, layout, "opentrons-ot2")  # as translate and export plan it
    stored = plan_from_sequence(planned.protocol, layout, "opentrons-ot2", planned.sequence)
    assert stored.platform.home.slot == "shaker"
    assert stored.sequence.digest() == planned.sequence.digest()
    # Compiled on the platform file as it is (plateflow compile): the plate starts in slot 2.
    raw = compile_protocol(protocol, layout, load_platform("opentrons-ot2"))
    assert plan_from_sequence(protocol, layout, "opentrons-ot2", raw).platform.home.slot == (
        "sample_plate")


_TARGETS = ("2", "offdeck", "module:shaker")
_ACTIONS = st.one_of(
    st.builds(lambda n: pause(f"Request {n}."), st.integers(0, 99)),
    st.builds(lambda t, n: by_hand(t, f"Move {n}."), st.sampled_from(_TARGETS),
              st.integers(0, 99)),
    st.just(DELAY),
    st.builds(lambda n: act.StepHeader(step=n, text=f"Step {n}"), st.integers(0, 9)),
)


def _tail_start(actions: list) -> int:
    """Where the run's last chain of by-hand requests begins (len(actions): none)."""
    end = len(actions)
    while end and isinstance(actions[end - 1], act.StepHeader):
        end -= 1
    begin = end
    while begin and isinstance(actions[begin - 1], act.Pause | act.MovePlate | act.StepHeader):
        begin -= 1
    return begin if begin < end else len(actions)


@given(st.lists(_ACTIONS, max_size=14), st.sampled_from(_TARGETS))
def test_merging_drops_no_request_and_never_adds_a_stop(actions, start):
    before = merged(*actions, start=start)  # counted as the lowering does
    stops = sum(1 for a in actions if isinstance(a, act.Pause)
                or (isinstance(a, act.MovePlate) and not a.gripper))
    assert len(before.pauses) + len(before.hand_moves) <= stops
    said = " ".join(before.pauses + before.hand_moves)
    tail = actions[_tail_start(actions):]
    leaves = any(isinstance(a, act.MovePlate) and a.target == "offdeck" for a in tail)
    pauses = [i for i, a in enumerate(tail) if isinstance(a, act.Pause)]
    for index, a in enumerate(actions):
        in_tail = index >= len(actions) - len(tail)
        if in_tail and leaves and pauses and index - (len(actions) - len(tail)) > pauses[-1]:
            continue  # the run's last trip ends with its last request: no carrying back
        if isinstance(a, act.Pause | act.MovePlate):
            assert a.message in said
    # The robot's own work is kept, in order; the plate ends where it ended before
    # (save the run's last trip, after which the robot has nothing left to do).
    assert [a for a in before.actions if isinstance(a, act.Delay | act.StepHeader)] == [
        a for a in actions if isinstance(a, act.Delay | act.StepHeader)]
    if not (leaves and pauses):
        moves = [a.target for a in actions if isinstance(a, act.MovePlate)]
        kept = [a.target for a in before.actions if isinstance(a, act.MovePlate)]
        assert (kept or [start])[-1] == (moves or [start])[-1]


@pytest.mark.robots
def test_pipetting_and_heating_on_the_heater_shaker_pass_opentrons_and_agree():
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="pool")
                                for r in ROWS for c in (1, 2)] + [
        WellAssignment(well=w, role=WellRole.SAMPLE, sample="pool") for w in ("A3", "B3")])
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "conjugate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 600, "shake_rpm": 500},
        {"op": "wash", "repeats": 2, "volume_ul": 250},
        {"op": "dispense", "reagent": "second antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 1800, "temperature_c": 37},
        {"op": "read", "wavelength_nm": 562}]})
    result = build_export(protocol, layout, "opentrons-ot2", verify=True)
    assert result.replay.differences == []
    assert not result.lowered.hand_moves and len(result.lowered.pauses) == 1  # the read
    script = result.script
    assert "temperature module" not in script.lower()
    assert "shaker.set_and_wait_for_temperature(37)" in script
    assert script.index("shaker.deactivate_heater()") > script.index("delay(seconds=1800")


def test_the_runs_last_trip_ends_with_the_read():
    # nothing follows: no lid back on, no plate carried back to an idle robot
    lowered = merged(DELAY, pause("Put the lid on the plate."),
                     by_hand("offdeck", "Take the plate off the robot."),
                     pause("Take the lid off the plate. Then: Read the plate at 450 nm."),
                     pause("Put the lid on the plate."), by_hand("2", "Put the plate back."))
    assert lowered.pauses == ["Put the lid on the plate. Then: Take the plate off the robot. "
                              "Then: Take the lid off the plate. Then: Read the plate at 450 nm."]
    assert not lowered.hand_moves


def test_a_last_trip_from_a_module_still_opens_its_latch():
    lowered = merged(DELAY, by_hand("offdeck", "Lift the plate off the shaker."),
                     pause("Read it."), by_hand("module:shaker", "Back."),
                     start="module:shaker")
    assert lowered.actions[-1] == act.Pause(step=0, rule="r", message=(
        "Lift the plate off the shaker. Then: Read it."), unlatch="module:shaker")


def test_a_trip_with_robot_work_after_it_still_brings_the_plate_back():
    lowered = merged(by_hand("offdeck", "Off."), pause("Read."), by_hand("2", "Back."), DELAY)
    assert lowered.pauses == ["Off. Then: Read. Then: Back."]


def test_a_closing_then_continue_moves_to_the_end_of_a_joined_message():
    assert act.join_requests("Load the TMB now, then continue", "Cover the plate.") == \
        "Load the TMB now. Then: Cover the plate."


@pytest.mark.parametrize("atmosphere", ["5% CO2", "CO2 incubator, 5% CO2, humidified"])
def test_an_incubator_trip_from_the_heater_shaker_opens_its_latch(atmosphere):
    """The plate on the heater-shaker goes to a CO2 incubator for 24 h: the pause asking for
    it opened no latch, so the plate could not be lifted off (the read pause did)."""
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="pool")
                                for r in ROWS for c in (1, 2)])
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "compound", "volume_ul": 50},
        {"op": "incubate", "duration_s": 600, "shake_rpm": 500},
        {"op": "incubate", "duration_s": 86400, "temperature_c": 37,
         "atmosphere": atmosphere},
        {"op": "dispense", "reagent": "resazurin", "volume_ul": 20},
        {"op": "read", "mode": "fluorescence", "excitation_nm": 560, "emission_nm": 590}]})
    script = build_export(protocol, layout, "opentrons-ot2").script
    lines = [line.strip() for line in script.splitlines()]
    at = next(i for i, line in enumerate(lines) if "incubator" in line and "pause(" in line)
    assert lines[at - 1] == "shaker.open_labware_latch()"
    assert lines[at + 1] == "shaker.close_labware_latch()"
