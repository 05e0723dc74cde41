"""The simulator: a fold of the command semantics over the robot's state.

Each command has one handler here that first checks its preconditions against
the :class:`~plateflow.simulate.state.RobotState` and then applies its effect.
A failed precondition raises :class:`Rejected`, which stops the fold; the
rejection names the command's index and says what to change.  The twin derives
everything from the platform file and the commands themselves, independently of
the compiler, so that it also judges sequences written by hand or by a model.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from plateflow.errors import PlatformError
from plateflow.gcpause import gc_paused
from plateflow.model.commands import (
    CommandSequence,
    SlotRef,
)
from plateflow.model.platform import Platform
from plateflow.model.platform_modules import fluorescence_outside
from plateflow.simulate import hygiene
from plateflow.simulate.clock import Clock
from plateflow.simulate.hygiene import HygieneError
from plateflow.simulate.pipetting import (
    Rejected,
    _aspirate,
    _dispense,
    _eject,
    _install,
    _mix,
    _select_1,
    _select_4,
    _select_head,
    _well_name,
)
from plateflow.simulate.result import Rejection, SimulationResult
from plateflow.simulate.sources import is_sample_well, place_of, source_well
from plateflow.simulate.state import TOLERANCE, RobotState


def simulate(sequence: CommandSequence, platform: Platform) -> SimulationResult:
    """Run ``sequence`` on ``platform``'s digital twin and return the verdict.

    The plate starts at ``platform.home`` with its lid off (parked on that deck's
    lid holder), every reservoir position named in ``sequence.reservoirs`` holds
    what the run will draw from it plus the dead volume (the bill of materials),
    wells hold ``sequence.preloaded`` volumes.  The first impossible command stops
    the fold: ``ok`` is False and ``rejection`` gives its index, op and a reason that
    says how to fix it.  Never raises for a bad sequence.
    """
    with gc_paused():
        result = _fold(sequence, platform)
    for load in result.bill_of_materials.reservoirs:  # loaded at a pause, not before the run
        if load.position in sequence.late_loads:
            load.loaded_at_pause = sequence.late_loads[load.position]
    return result


def _fold(sequence: CommandSequence, platform: Platform) -> SimulationResult:
    commands = sequence.commands
    try:
        state = RobotState.initial(platform, sequence.plate_size, sequence.reservoirs)
        # A sequence that does not say how its washes were planned (written by hand or by
        # a model) is judged by the platform's own policy.
        state.wash_policy = (sequence.wash_policy if "wash_policy" in sequence.model_fields_set
                             else platform.wash_policy)
        state.dry_wells = frozenset(sequence.wells) if sequence.wells else None
        state.over_cells = frozenset(sequence.over_cells)
        _preload(state, sequence)
    except (PlatformError, Rejected) as exc:
        first = commands[0] if commands else None
        rejection = Rejection(index=0, op=first.op if first else "", reason=str(exc))
        return SimulationResult(ok=False, rejection=rejection, commands_run=0)
    # The run clock (plateflow.simulate.clock): fixed durations per op, plus each volume's
    # time at the script's flow rates where the heads' pipettes are known.
    clock = Clock(platform, sequence)
    seconds, durations, timed = clock.seconds, platform.durations_s, clock.timed
    for index, command in enumerate(commands):
        op = command.op
        # the active head is the simulator's own (it knows partial and named heads)
        took = state.took = seconds(command, state.current.head if state.current else None) \
            if timed else durations.get(op, 0.0)
        try:
            _HANDLERS[op](state, command, index)
        except (Rejected, HygieneError) as exc:
            rejection = Rejection(index=index, op=command.op, reason=str(exc),
                                  step=command.step, rule=command.rule)
            return _result(state, rejection, index)
        state.time_s += took
    return _result(state, None, len(commands))


# --- results ------------------------------------------------------------------------------

def _result(state: RobotState, rejection: Rejection | None, run: int) -> SimulationResult:
    # Built as plain data and validated in one go (pydantic-core is fastest that way).
    wells = {}
    for well in state.plate.wells():
        vessel = state.wells.get(well)
        if vessel is None or not vessel.entries:
            continue
        history = vessel.entries
        contents = {k: v for k, v in vessel.parts.items() if v > TOLERANCE}
        wells[well] = {
            "well": well, "final_volume_ul": vessel.volume if contents else 0.0,
            "contents": contents,
            "entries": history,
        }
    loads = []
    for p, drawn in sorted(state.drawn.items()):
        dead, capacity = source_well(state.platform, p)
        loads.append({"position": p, "liquid": state.reservoir_liquid.get(p, ""),
                      "place": place_of(state.platform, p),
                      "sample_well": is_sample_well(state.platform, p),
                      "drawn_ul": drawn, "dead_volume_ul": dead, "load_ul": drawn + dead,
                      "capacity_ul": capacity})
    sizes: dict[float, int] = {}
    for size in state.tip_types.values():
        sizes[size] = sizes.get(size, 0) + 1
    tips = {f"{size:g} µL tip": count for size, count in sorted(sizes.items(), reverse=True)}
    where = f"{state.plate_at.deck}/{state.plate_at.slot}" if state.plate_at else "transporter"
    return SimulationResult.model_validate({
        "ok": rejection is None, "rejection": rejection, "commands_run": run, "wells": wells,
        "bill_of_materials": {
            "reservoirs": loads, "plate_start": _plate_start(state),
            "tips": tips,
            "solution_waste_ul": state.waste_ul,
        },
        "estimated_time_s": state.time_s, "plate_location": where, "lid_on": state.lid_on,
        "longest_empty_s": state.longest_dry[0], "longest_empty_well": state.longest_dry[1],
        "longest_empty_step": state.longest_dry[2],
        "warnings": hygiene.hygiene_warnings(state),
    })


def _plate_start(state: RobotState) -> list[dict]:
    """What the wells held before the first command, one entry per liquid and volume."""
    groups: dict[tuple[str, float], list[str]] = {}
    for well in state.plate.wells():
        vessel = state.wells.get(well)
        for entry in vessel.entries if vessel is not None else ():
            if entry.index != -1:
                break  # the preloaded entries come first
            groups.setdefault((entry.liquid, entry.volume_ul), []).append(well)
    return [{"liquid": liquid, "volume_ul": volume, "wells": wells}
            for (liquid, volume), wells in groups.items()]


def _preload(state: RobotState, sequence: CommandSequence) -> None:
    """Wells hold their ``preloaded`` volumes, of the liquid ``preloaded_liquids`` names."""
    for name, volume in sequence.preloaded.items():
        well = _well_name(state.plate, name)
        if volume < 0 or volume > state.well_capacity + TOLERANCE:
            raise Rejected(f"preloaded volume {volume:g} µL in {well} does not fit its "
                           f"{state.well_capacity:g} µL")
        if volume > 0:
            liquid = sequence.preloaded_liquids.get(name) or sequence.preloaded_liquid(well)
            state.well(well).add({liquid: volume}, volume)
            state.record(well, -1, None, "add", {liquid: volume})


# --- plate moves and lid ------------------------------------------------------------------

def _gripper_deck(state: RobotState, module: str) -> str:
    handlers = state.platform.handlers
    return handlers.plate_loader.deck if module == "plate_loader" else \
        handlers.liquid_handler.deck


def _slot(state: RobotState, ref: SlotRef) -> None:
    try:
        state.platform.require_slot(ref)
    except PlatformError as exc:
        raise Rejected(str(exc)) from None


def _not_moving(state: RobotState, what: str) -> SlotRef:
    if state.plate_at is None:
        raise Rejected(f"{what}: the plate is in the plate transporter: PUT it down first")
    shaker = state.platform.modules.shaker.slot
    if state.shaker_rpm is not None and state.plate_at == shaker:
        raise Rejected(f"{what}: the plate is on the running shaker: SHAKE_OFF first")
    return state.plate_at


def _reader_door(state: RobotState, ref: SlotRef) -> None:
    if ref == state.platform.modules.reader.slot and not state.reader_open:
        raise Rejected("the reader is closed: ANALYZER_OPEN before moving a plate in or out")


def _trans(state: RobotState, command: Any, index: int) -> None:
    where = _not_moving(state, "TRANS")
    deck = _gripper_deck(state, command.module)
    for ref in (command.source, command.dest):
        _slot(state, ref)
        if ref.deck != deck:
            raise Rejected(f"the {command.module} gripper works on the {deck} deck only, not "
                           f"{ref.deck}/{ref.slot}: use GET/PUT to change decks")
    if where != command.source:
        raise Rejected(f"the plate is at {where.deck}/{where.slot}, not at "
                       f"{command.source.deck}/{command.source.slot}: move it from where it is")
    if not state.platform.holds_plate(command.dest):
        raise Rejected(f"{command.dest.deck}/{command.dest.slot} cannot hold a plate: choose a "
                       "plate slot")
    _reader_door(state, command.source)
    _reader_door(state, command.dest)
    state.place_plate(command.dest)


def _exchange(state: RobotState, ref: SlotRef, op: str) -> None:
    _slot(state, ref)
    exchange = state.platform.handlers.plate_transporter.exchange
    if ref not in exchange:
        names = ", ".join(f"{e.deck}/{e.slot}" for e in exchange)
        raise Rejected(f"{op}: the plate transporter only reaches {names}, not "
                       f"{ref.deck}/{ref.slot}")


def _get(state: RobotState, command: Any, index: int) -> None:
    where = _not_moving(state, "GET")
    _exchange(state, command.source, "GET")
    if where != command.source:
        raise Rejected(f"GET: the plate is at {where.deck}/{where.slot}, not at "
                       f"{command.source.deck}/{command.source.slot}")
    state.place_plate(None)


def _put(state: RobotState, command: Any, index: int) -> None:
    if state.plate_at is not None:
        raise Rejected("PUT without a plate in the plate transporter: GET it first")
    _exchange(state, command.dest, "PUT")
    state.place_plate(command.dest)


def _lid_deck(state: RobotState, module: str, op: str) -> SlotRef:
    where = _not_moving(state, op)
    deck = _gripper_deck(state, module)
    if where.deck != deck:
        raise Rejected(f"{op} by the {module} works on the {deck} deck, but the plate is on "
                       f"{where.deck}: use that deck's handler")
    holder = state.platform.lid_holder(deck)
    if holder is None:
        raise Rejected(f"deck {deck} has no lid holder")
    return holder


def _cap_open(state: RobotState, command: Any, index: int) -> None:
    holder = _lid_deck(state, command.module, "CAP_OPEN")
    if not state.lid_on:
        raise Rejected("CAP_OPEN: the lid is already off")
    state.lid_at = holder


def _cap_close(state: RobotState, command: Any, index: int) -> None:
    holder = _lid_deck(state, command.module, "CAP_CLOSE")
    if state.lid_on:
        raise Rejected("CAP_CLOSE: the lid is already on")
    if state.lid_at != holder:
        at = state.lid_at
        raise Rejected(f"CAP_CLOSE: the lid is parked on {at.deck}/{at.slot}, not on this "
                       "deck: close it where the lid is")  # type: ignore[union-attr]
    state.lid_at = None


# --- environment and reader ---------------------------------------------------------------

def _temp_on(state: RobotState, command: Any, index: int) -> None:
    heater = state.platform.modules.heating_plate
    if not heater.min_c <= command.temperature_c <= heater.max_c:
        raise Rejected(f"{command.temperature_c:g} °C is outside the heating plate's "
                       f"{heater.min_c:g} to {heater.max_c:g} °C")
    state.heater_c = command.temperature_c


def _temp_off(state: RobotState, command: Any, index: int) -> None:
    state.heater_c = None


def _shake_on(state: RobotState, command: Any, index: int) -> None:
    modules = state.platform.modules
    shaker = modules.shaker
    if not shaker.min_rpm <= command.speed_rpm <= shaker.max_rpm:
        raise Rejected(f"{command.speed_rpm:g} rpm is outside the shaker's {shaker.min_rpm:g} "
                       f"to {shaker.max_rpm:g} rpm")
    celsius = command.temperature_c
    if celsius is not None:
        span = shaker.temperature_range(modules.heating_plate)
        if span is None:
            raise Rejected(f"the shaker of platform {state.platform.id} is not heated, so it "
                           f"cannot shake at {celsius:g} °C: incubate on the heating plate "
                           "(TEMPPLATE_ON), or shake without a temperature")
        if not span[0] <= celsius <= span[1]:
            raise Rejected(f"{celsius:g} °C is outside the heated shaker's {span[0]:g} to "
                           f"{span[1]:g} °C")
    if state.plate_at != shaker.slot:
        raise Rejected(f"SHAKE_ON: the plate is not on the shaker "
                       f"({shaker.slot.deck}/{shaker.slot.slot}): TRANS it there first")
    state.shaker_rpm = command.speed_rpm


def _shake_off(state: RobotState, command: Any, index: int) -> None:
    state.shaker_rpm = None


def _wait(state: RobotState, command: Any, index: int) -> None:
    state.time_s += command.seconds


def _pause(state: RobotState, command: Any, index: int) -> None:
    """A pause; liquid the user pipettes by hand meanwhile (``adds``) goes into the wells."""
    if not command.adds:
        return
    if state.plate_at is None:
        raise Rejected("PAUSE asks for liquid to be pipetted by hand while the plate is in "
                       "the plate transporter: PUT it on a slot first")
    if state.lid_on:
        raise Rejected("PAUSE asks for liquid to be pipetted by hand into the plate, but its "
                       "lid is on: CAP_OPEN first")
    limit = state.well_capacity + TOLERANCE
    for add in command.adds:
        well = _well_name(state.plate, add.well)
        vessel = state.well(well)
        if vessel.volume + add.volume_ul > limit:
            raise Rejected(f"well {well} overfilled by hand: it would hold "
                           f"{vessel.volume + add.volume_ul:g} µL, more than its "
                           f"{state.well_capacity:g} µL: lower the volume")
        parts = {add.liquid: add.volume_ul}
        hygiene.refilled(state, well, state.time_s, command.step)
        vessel.add(parts, add.volume_ul)
        state.record(well, index, command.step, "add", parts)


def _analyzer_open(state: RobotState, command: Any, index: int) -> None:
    state.reader_open = True


def _analyzer_close(state: RobotState, command: Any, index: int) -> None:
    state.reader_open = False


def _analyzer_start(state: RobotState, command: Any, index: int) -> None:
    reader = state.platform.modules.reader
    state.time_s += command.program_s  # a kinetic program: the plate stays in the reader
    if state.plate_at != reader.slot:
        raise Rejected(f"ANALYZER_START: the plate is not in the reader "
                       f"({reader.slot.deck}/{reader.slot.slot}): TRANS it there first")
    if state.lid_on:
        raise Rejected("ANALYZER_START: reading with the lid on: CAP_OPEN before the read")
    if command.mode not in reader.modes:
        raise Rejected(f"the reader cannot measure {command.mode} (it does "
                       f"{', '.join(reader.modes)})")
    if command.mode == "absorbance":
        if command.wavelength_nm is None:
            raise Rejected("an absorbance read needs a wavelength")
        limits = reader.absorbance_nm
        for value in [command.wavelength_nm, *command.reference_nm]:
            if not limits.min <= value <= limits.max:
                raise Rejected(f"{value:g} nm is outside the reader's absorbance range "
                               f"{limits.min:g} to {limits.max:g} nm")
    elif command.mode == "fluorescence" and (problem := fluorescence_outside(
            reader, command.excitation_nm,
            [command.emission_nm, *command.extra_emission_nm])):
        raise Rejected(problem)


_HANDLERS: dict[str, Callable[[RobotState, Any, int], None]] = {
    "SELECT_4_CHANNEL": _select_4,
    "SELECT_1_CHANNEL": _select_1,
    "SELECT_HEAD": _select_head,
    "INSTALL": _install,
    "ASPIRATE": _aspirate,
    "DISPENSE": _dispense,
    "MIX": _mix,
    "EJECT": _eject,
    "TRANS": _trans,
    "CAP_OPEN": _cap_open,
    "CAP_CLOSE": _cap_close,
    "GET": _get,
    "PUT": _put,
    "TEMPPLATE_ON": _temp_on,
    "TEMPPLATE_OFF": _temp_off,
    "SHAKE_ON": _shake_on,
    "SHAKE_OFF": _shake_off,
    "WAIT": _wait,
    "PAUSE": _pause,
    "ANALYZER_OPEN": _analyzer_open,
    "ANALYZER_START": _analyzer_start,
    "ANALYZER_CLOSE": _analyzer_close,
}
"""The semantics of each command: check its preconditions, then apply its effect."""
