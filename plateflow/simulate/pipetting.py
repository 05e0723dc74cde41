"""The simulator's liquid-handler commands: head selection, tips, aspirate, dispense, mix.

Each handler checks its preconditions against the
:class:`~plateflow.simulate.state.RobotState` (raising :class:`Rejected` with what to
change) and then applies its effect; :mod:`plateflow.simulate.simulator` folds them
with the other modules' commands.
"""

from __future__ import annotations

from typing import Any

from plateflow.model.commands import PlateWells
from plateflow.model.layout import PlateFormat
from plateflow.simulate import hygiene
from plateflow.simulate.drops import check_drop
from plateflow.simulate.partial_tips import Rejected, check_partial_tips
from plateflow.simulate.result import LedgerEntry
from plateflow.simulate.state import TOLERANCE, HeadState, RobotState, Vessel

_CANONICAL: dict[tuple[int, str], str] = {}
"""(plate size, well name as written) -> canonical name; names repeat across commands."""


def _well_name(plate: PlateFormat, name: str) -> str:
    try:
        return _CANONICAL[(plate.size, name)]
    except KeyError:
        pass
    try:
        canonical = _CANONICAL[(plate.size, name)] = plate.normalize(name)
        return canonical
    except Exception as exc:  # LayoutError; its message names the well and the plate
        raise Rejected(str(exc)) from None


# --- liquid handler -----------------------------------------------------------------------

def _select(state: RobotState, channels: int, select_op: str | None) -> None:
    handler = state.platform.handlers.liquid_handler
    heads = handler.heads
    head = next((h for h in heads if select_op and h.select == select_op and (
        select_op != "SELECT_HEAD" or h.channels == channels)), None) or \
        handler.head_for(channels)
    if head is None:
        partial = [f"{h.name} from {h.partial_min}" for h in heads if h.partial_min]
        raise Rejected(f"platform {state.platform.id} has no {channels}-channel head "
                       f"(it has {', '.join(h.name for h in heads)}"
                       + (f"; partial tip pickup: {', '.join(partial)} nozzles" if partial
                          else "") + ")")
    if head.name not in state.heads:  # a partial configuration of a head, first used
        state.heads[head.name] = HeadState(head=head)
    for other in state.heads.values():
        # One mount's nozzles: its layout changes only without tips on (as on Opentrons).
        if other.head.name != head.name and other.tips is not None and \
                other.head.physical == head.physical:
            raise Rejected(f"selecting the {head.name} head while the {other.head.name} "
                           "head of the same pipette holds tips: EJECT them first (a nozzle "
                           "layout changes only without tips)")
    state.active = head.name
    state.current = state.heads[head.name]


def _select_4(state: RobotState, command: Any, index: int) -> None:
    _select(state, 4, "SELECT_4_CHANNEL")


def _select_1(state: RobotState, command: Any, index: int) -> None:
    _select(state, 1, "SELECT_1_CHANNEL")


def _select_head(state: RobotState, command: Any, index: int) -> None:
    # A head selected by its channel count: one selected with SELECT_HEAD first (a second
    # 1-channel pipette beside the usual one), else the head of that count.
    _select(state, command.channels, "SELECT_HEAD")


def _active(state: RobotState):
    head = state.head()
    if head is None:
        raise Rejected("no head is selected: SELECT_4_CHANNEL or SELECT_1_CHANNEL first")
    return head


def _armed(state: RobotState, action: str):
    head = state.current  # _active(), inline: every ASPIRATE and DISPENSE asks
    if head is None:
        head = _active(state)
    if head.tips is None:
        raise Rejected(f"{action} without a tip on the {head.head.name} head: INSTALL tips "
                       "first")
    return head


def _install(state: RobotState, command: Any, index: int) -> None:
    head = _active(state)
    if head.tips is not None:
        raise Rejected(f"INSTALL with tips already on the {head.head.name} head: EJECT first")
    channels = head.head.channels
    if len(command.tips) != channels:
        raise Rejected(f"INSTALL names {len(command.tips)} tips for the {channels}-channel "
                       f"head: give exactly {channels}")
    available = state.platform.tips.total
    for tip in command.tips:
        if tip < 0 or tip >= available:
            raise Rejected(f"out of tips: tip {tip} does not exist (the platform holds "
                           f"{available} tips, 0 to {available - 1}); use fewer tips or "
                           "refill the racks in a separate run")
        if tip in state.used_tips and tip not in state.parked:
            raise Rejected(f"tip {tip} was already used: take an unused tip")
    if len(set(command.tips)) != len(command.tips):
        raise Rejected("INSTALL names the same tip twice")
    if head.head.partial_of is not None:
        check_partial_tips(state, command.tips)
    state.used_tips.update(command.tips)
    size = head.head.tip_capacity_ul or state.platform.tips.capacity_ul
    for tip in command.tips:  # a p20 beside a p300: two tip types to load
        state.tip_types.setdefault(tip, size)
    state.parked.difference_update(command.tips)
    head.tips = list(command.tips)
    head.contents = [Vessel() for _ in command.tips]


def _eject(state: RobotState, command: Any, index: int) -> None:
    head = _active(state)
    if head.tips is None:
        raise Rejected(f"EJECT without tips on the {head.head.name} head: nothing to eject")
    if command.park:
        if head.head.partial_of is not None:
            raise Rejected(f"EJECT park on the {head.head.name} head: a partial nozzle layout "
                           "cannot put tips back into the rack (Opentrons refuses it); drop "
                           "them and take fresh tips")
        if any(tip.volume > TOLERANCE for tip in head.contents):
            raise Rejected("EJECT park with liquid in the tips: dispense it first (only "
                           "empty tips go back into the rack)")
        state.parked.update(head.tips)
    head.tips = None
    head.contents = []


def _plate_wells(state: RobotState, location: PlateWells, channels: int, what: str
                 ) -> tuple[list[str], list[Vessel]]:
    """Check the plate can be pipetted and the wells suit the head; return canonical names."""
    where = state.plate_at
    if where is None:
        raise Rejected(f"{what}: the plate is in the plate transporter: PUT it on a slot first")
    if not state.plate_pipettable:
        raise Rejected(f"{what}: the plate is at {where.deck}/{where.slot}, where the liquid "
                       "handler cannot pipette: TRANS it to a pipettable slot (e.g. "
                       "main/sample_plate) first")
    if state.lid_at is None:  # lid_on, without the property call
        raise Rejected(f"{what}: the plate's lid is on: CAP_OPEN first")
    key = (state.active, id(location))
    known = state.groups.get(key)
    if known is not None:
        return known
    # Another location object naming the same wells (e.g. loaded from JSON) reuses the check.
    by_names = (state.active, tuple(location.wells))
    known = state.groups_by_name.get(by_names)
    if known is not None:
        state.groups[key] = known
        return known
    wells = [_well_name(state.plate, w) for w in location.wells]
    head = state.head()
    assert head is not None
    if len(wells) != channels:
        raise Rejected(f"wrong head for the group: {len(wells)} well(s) "
                       f"({', '.join(wells)}) for the {channels}-channel {head.head.name} head: "
                       f"give one well per channel or select another head")
    if channels > 1 and not _in_line(state, wells):
        raise Rejected(f"wrong head for the group: wells {', '.join(wells)} do not sit in a "
                       f"line under the {head.head.name} head's channels "
                       f"({head.head.spacing_mm:g} mm apart along a {head.head.line_axis()}): "
                       "group neighbouring wells or use the 1-channel head")
    known = state.groups[key] = state.groups_by_name[by_names] = (
        wells, [state.well(w) for w in wells])
    return known


def _in_line(state: RobotState, wells: list[str]) -> bool:
    """Channels k = 0.. land at well centres spaced ``spacing_mm`` along the head's axis."""
    head = state.head()
    assert head is not None
    spacing, axis = head.head.spacing_mm, head.head.line_axis()
    points = [state.centre(w) for w in wells]
    x0, y0 = points[0]
    for k, (x, y) in enumerate(points):
        ex, ey = (x0 + k * spacing, y0) if axis == "row" else (x0, y0 + k * spacing)
        if abs(x - ex) > 0.1 or abs(y - ey) > 0.1:
            return False
    return True


def _aspirate(state: RobotState, command: Any, index: int) -> None:
    head = state.current  # _armed(), inline for the usual case: every ASPIRATE asks
    if head is None or head.tips is None:
        head = _armed(state, "aspirate")
    fields = command.__dict__  # the fields themselves: a model's getattr costs more
    volume = fields["volume_ul"]
    size = head.tip_ul or state.tip_capacity  # the head's own pipette's tips
    capacity = size + TOLERANCE
    tips = head.contents
    for tip in tips:
        if tip.volume + volume > capacity:
            raise Rejected(f"aspirating {volume:g} µL would put {tip.volume + volume:g} µL in a "
                           f"{size:g} µL tip: split the volume into several trips")
    source = fields["source"]
    kind = source.kind
    if kind == "reservoir":
        liquid = _draw(state, source.position, volume * len(tips), fields["liquid"])
        if state.tip_dirt:  # hygiene.check_source, skipped while no tip is dirty
            hygiene.check_source(state, head.tips, source.position, liquid, index)
        for tip in tips:  # tip.add_liquid(liquid, volume), inline: every fill draw
            parts = tip.parts
            parts[liquid] = parts.get(liquid, 0.0) + volume
            tip.volume += volume
    elif kind == "plate":
        wells, vessels = _plate_wells(state, source, head.channels, "aspirate")
        for well, vessel in zip(wells, vessels, strict=True):
            if vessel.volume + TOLERANCE < volume:
                raise Rejected(f"well {well} holds {vessel.volume:g} µL, less than the "
                               f"{volume:g} µL to aspirate: aspirate what it holds")
        step = fields["step"]
        end = state.time_s + state.took  # state.end_of("ASPIRATE"), inline
        dry, empty_since = state.dry_wells, state.empty_since
        # The wells of one command mostly move the same amount of one liquid (a wash cycle:
        # 10 µL of wash buffer from each of four wells), and a ledger entry is a value
        # nobody changes once made: such wells share one entry instead of each making its
        # own (~49,000 entries at 1536 wells); only a positive float amount is shared.
        made: LedgerEntry | None = None
        for well, vessel, tip in zip(wells, vessels, tips, strict=True):
            # hygiene.emptied inline: four wells a command, tens of thousands of commands
            # at 1536 wells, the same arithmetic
            if volume >= vessel.volume > 0 and not tip.parts:
                # vessel.pour(tip, volume) where all of it goes into an empty tip (every
                # emptying of a wash): the tip adopts the well's dict, as pour does
                parts = vessel.parts
                vessel.parts = {}
                vessel.volume = 0.0
                tip.parts = parts
                tip.volume += volume
            else:
                parts = vessel.pour(tip, volume)
            entries = vessel.entries
            for liquid, amount in parts.items():
                if made is not None and made.volume_ul == amount and made.liquid == liquid \
                        and type(amount) is float:
                    entries.append(made)  # the well before moved the same: one entry
                    continue
                made = LedgerEntry(index, step, "remove", liquid, amount)
                entries.append(made)
                if type(amount) is not float or not amount > 0:
                    made = None  # 4 and 4.0, 0.0 and -0.0: equal, not the same JSON
            if vessel.volume <= TOLERANCE and (dry is None or well in dry):
                empty_since[well] = end
        hygiene.touch(state, head.tips, "the contents of well {}", index, wells[0])
    else:
        raise Rejected("cannot aspirate from the solution waste: aspirate from a reservoir "
                       "position or plate wells")


def _draw(state: RobotState, position: int, volume: float, label: str) -> str:
    limits = state.source_limits.get(position)
    if limits is None:
        limits = state.source_limits[position] = _source_limits(state, position)
    liquid, dead, capacity = limits
    if label and label != liquid and " ".join(label.lower().split()) != " ".join(
            liquid.lower().split()):
        raise Rejected(f"the command expects {label!r} but reservoir {position} holds "
                       f"{liquid!r}: aspirate from the position that holds it")
    drawn = state.drawn.get(position, 0.0) + volume
    need = drawn + dead
    if need > capacity + TOLERANCE:
        raise Rejected(f"reservoir {position} ({liquid}) is over capacity: the run needs "
                       f"{need:g} µL with the {dead:g} µL dead volume but it "
                       f"holds {capacity:g} µL; spread the liquid over two "
                       "positions")
    state.drawn[position] = drawn
    return liquid


def _source_limits(state: RobotState, position: int) -> tuple[str, float, float]:
    """(liquid, dead µL, capacity µL) of a reservoir position, checked: asked of the
    platform once per position and run, not at each of its thousands of draws."""
    grid = state.platform.reservoir
    if not 1 <= position <= grid.positions:
        raise Rejected(f"reservoir {position} does not exist (positions 1 to {grid.positions})")
    liquid = state.reservoir_liquid.get(position)
    if liquid is None:
        raise Rejected(f"reservoir {position} holds nothing: name its liquid in the "
                       "sequence's reservoirs map, or aspirate from a loaded position")
    return liquid, grid.dead_volume(position), grid.capacity(position)


def _dispense(state: RobotState, command: Any, index: int) -> None:
    head = state.current  # _armed(), inline for the usual case: every DISPENSE asks
    if head is None or head.tips is None:
        head = _armed(state, "dispense")
    fields = command.__dict__  # as in _aspirate
    volume = fields["volume_ul"]
    tips = head.contents
    for tip in tips:
        if tip.volume + TOLERANCE < volume:
            raise Rejected(f"dispensing {volume:g} µL but the tip holds only {tip.volume:g} µL: "
                           "dispense at most what was aspirated")
    dest = fields["dest"]
    kind = dest.kind
    if kind == "plate":
        wells, vessels = _plate_wells(state, dest, head.channels, "dispense")
        limit = state.well_capacity + TOLERANCE
        for well, vessel in zip(wells, vessels, strict=True):
            if vessel.volume + volume > limit:
                raise Rejected(f"well {well} overfilled: it would hold {vessel.volume + volume:g} "
                               f"µL, more than the {state.well_capacity:g} µL of a "
                               f"{state.plate.size}-well plate well; lower the volume")
        step = fields["step"]
        end = state.time_s + state.took  # state.end_of("DISPENSE"), inline
        above = fields["above"]
        if above or fields["touch_off"]:  # a drop that stays on the tip, or a touch-off
            check_drop(state, head.tip_ul or state.tip_capacity, volume, above,
                       fields["touch_off"], wells)
        if not above and any(v.volume > TOLERANCE for v in vessels):
            into = next(w for w, v in zip(wells, vessels, strict=True) if v.volume > TOLERANCE)
            hygiene.touch(state, head.tips, "the liquid in well {} (dispensed from below its "
                          "surface)", index, into)
        elif not above:
            hygiene.touch_residue(state, head.tips, tips, wells, vessels, index)
        empty_since = state.empty_since
        made: LedgerEntry | None = None  # as in _aspirate: wells that got the same share it
        for well, vessel, tip in zip(wells, vessels, tips, strict=True):
            if empty_since:  # a dry interval to close (hygiene.refilled) only while one is open
                since = empty_since.pop(well, None)  # hygiene.refilled, inline (as above)
                if since is not None and end - since > state.longest_dry[0]:
                    state.longest_dry = (end - since, well, step)
            if volume >= tip.volume > 0 and not vessel.parts:
                # tip.pour(vessel, volume) where all of it goes into an empty well (every
                # fill of a wash): the well adopts the tip's dict, as pour does
                parts = tip.parts
                tip.parts = {}
                tip.volume = 0.0
                vessel.parts = parts
                vessel.volume += volume
            else:
                parts = tip.pour(vessel, volume)  # the tip empties into the well every trip
            entries = vessel.entries
            for liquid, amount in parts.items():
                if made is not None and made.volume_ul == amount and made.liquid == liquid \
                        and type(amount) is float:
                    entries.append(made)  # the well before moved the same: one entry
                    continue
                made = LedgerEntry(index, step, "add", liquid, amount)
                entries.append(made)
                if type(amount) is not float or not amount > 0:
                    made = None  # 4 and 4.0, 0.0 and -0.0: equal, not the same JSON
    elif kind == "waste":
        hygiene.touch(state, head.tips, "the solution waste", index)
        for tip in tips:
            held = tip.volume
            if held > 0 and volume >= held:  # tip.drain(volume) of everything, inline
                tip.parts.clear()
                tip.volume = 0.0
            else:
                tip.drain(volume)
        state.waste_ul += volume * len(tips)
        capacity = state.waste_capacity
        if state.waste_ul > capacity + TOLERANCE:
            raise Rejected(f"the solution waste overflows ({state.waste_ul:g} of "
                           f"{capacity:g} µL): empty it in a separate run")
    else:
        raise Rejected(f"dispensing into reservoir {dest.position} would contaminate it: "
                       "dispense into plate wells or the solution waste")


def _mix(state: RobotState, command: Any, index: int) -> None:
    head = _armed(state, "mix")
    wells, vessels = _plate_wells(state, command.location, head.head.channels, "mix")
    capacity = head.head.tip_capacity_ul or state.platform.tips.capacity_ul
    for tip in head.contents:
        if tip.volume + command.volume_ul > capacity + TOLERANCE:
            raise Rejected(f"mixing {command.volume_ul:g} µL does not fit the {capacity:g} µL "
                           "tip: lower the mix volume")
    for well, vessel in zip(wells, vessels, strict=True):
        held = vessel.volume
        if held + TOLERANCE < command.volume_ul:
            raise Rejected(f"well {well} holds {held:g} µL, less than the {command.volume_ul:g} "
                           "µL mix volume: mix at most what the well holds")
    hygiene.touch(state, head.tips, "the contents of well {} (mixing)", index, wells[0])

