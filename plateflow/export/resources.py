"""The user's resource stops (full tip racks, a refilled source, an emptied waste) placed
where the wells can wait.

A robot runs out of tips, of a reagent or of waste room at some command; a pause there is
harmless during an incubation (the wells hold liquid, the step is timed from when the user
continues) and harmful elsewhere: in the middle of a wash it leaves the emptied wells dry
for as long as the user takes, inside a timed development (a substrate until its stop) it
lets the colour develop as long.  So the lowering is walked once to see where each resource
runs out; every such stop outside an incubation moves back to the start of the incubation
before it (the racks replaced, the source topped up, the waste emptied early), and the walk
is done again with those stops forced, until nothing moves.  A stretch that needs more
than a full resource keeps its stop where it falls: nothing better exists, except for a
reagent refill between the first and the last well of one addition, or inside a timed
development: the wells filled first would wait (develop) while the user pours, so the run
is refused with what to change (:func:`refill_inside`).  The compiler gives a reagent
larger than one channel as many channels as are free (:mod:`plateflow.compile.channels`),
so this is left only where none is.
"""

from __future__ import annotations

from collections.abc import Iterator

from plateflow.compile.developments import developments
from plateflow.errors import CompileError
from plateflow.export import actions as act
from plateflow.export.heads import head_channels
from plateflow.model import commands as cmd

EPSILON = 1e-6
MAX_PASSES = 8

Resource = tuple[str, object]
"""("tips", pipette name) | ("source", (labware, well)) | ("waste", (labware, well))."""


class ResourceStops:
    """Resource pauses of :class:`plateflow.export.lowering._Lowering` (a mixin)."""

    forced: dict[int, list[Resource]]
    events: list[tuple[int, Resource]]

    def _forced_stops(self, index: int, c: cmd.BaseModel) -> None:
        """The resource stops moved to command ``index`` (an incubation's start)."""
        for kind, key in self.forced.get(index, ()):
            if kind == "tips":
                self._swap_racks(c, str(key), early=True)
            elif kind == "source":
                self._refill(c, key, early=True)  # type: ignore[arg-type]
            else:
                self._empty_waste(c, key, early=True)  # type: ignore[arg-type]

    def _swap_racks(self, c: cmd.BaseModel, name: str, early: bool = False) -> None:
        cursor = self.cursors[name]  # type: ignore[attr-defined]
        places = ", ".join(self.backend.tip_locations[r] for r in cursor.racks)  # type: ignore[attr-defined]
        self.pause(c, f"Replace the {'' if early else 'empty '}{name} tip rack(s) in {places} "  # type: ignore[attr-defined]
                   f"with full ones{self._early(c) if early else '.'}")
        self.emit(act.ResetTips(step=c.step, rule=c.rule, pipette=name))  # type: ignore[attr-defined]
        cursor.swap()
        self.spots.clear()  # type: ignore[attr-defined]  # parked tips went with the old racks
        self._note(c, ("tips", name), early)

    def _refill(self, c: cmd.BaseModel, key: tuple[str, str], early: bool = False) -> float:
        labware, well = key
        placement = self.backend.labware[labware]  # type: ignore[attr-defined]
        full = self.capacity.get(key, placement.well_capacity_ul or 0.0)  # type: ignore[attr-defined]
        liquid = self.liquid_at.get(key, "")  # type: ignore[attr-defined]
        self.pause(c, f"Refill {placement.label or labware} {well} ({liquid}) to "  # type: ignore[attr-defined]
                   f"{full / 1000:g} mL{self._early(c) if early else '.'}")
        self.emit(act.RefillSource(step=c.step, rule=c.rule, labware=labware, well=well,  # type: ignore[attr-defined]
                                   volume_ul=full))
        self.levels[key] = full  # type: ignore[attr-defined]
        self._note(c, ("source", key), early)
        return full

    def _empty_waste(self, c: cmd.BaseModel, key: tuple[str, str], early: bool = False) -> None:
        labware, well = key
        label = self.backend.labware[labware].label or labware  # type: ignore[attr-defined]
        self.pause(c, f"Empty the {label}{self._early(c) if early else '.'}")  # type: ignore[attr-defined]
        self.emit(act.RefillSource(step=c.step, rule=c.rule, labware=labware, well=well,  # type: ignore[attr-defined]
                                   volume_ul=0.0))
        self.levels[key] = 0.0  # type: ignore[attr-defined]
        self._note(c, ("waste", key), early)

    def _early(self, c: cmd.BaseModel) -> str:
        """Why the stop comes now: ahead of what needs the resource, or, inside a wash
        (a soak point), while every well holds liquid."""
        steps = self.plan.protocol.instrument  # type: ignore[attr-defined]
        step = c.step  # type: ignore[attr-defined]
        if step is not None and step < len(steps) and steps[step].op == "wash":
            return _SOAKING
        return _EARLY

    def _note(self, c: cmd.BaseModel, resource: Resource, early: bool) -> None:
        if not early:
            self.events.append((self.index, resource))  # type: ignore[attr-defined]


_EARLY = " now, ahead of the wash or timed development that follows."
_SOAKING = (" now, while every well of this wash holds liquid (the wash goes on when you "
            "continue; no well stands empty meanwhile).")


def safe_points(plan) -> list[int]:  # noqa: ANN001 - a Plan (no import circle)
    """Command indices where a resource stop may stand: the first command of every
    incubation step (the wells hold liquid and the wait is timed from the user's return),
    but not of an incubation inside a timed development."""
    steps = plan.protocol.instrument
    developing = {s for sub, end in developments(plan.protocol) for s in range(sub, end + 1)}
    points, seen = [], set()
    for index, command in enumerate(plan.sequence.commands):
        step = command.step
        if step is None or step in seen or step >= len(steps):
            continue
        seen.add(step)
        if steps[step].op == "incubate" and step not in developing:
            points.append(index)
    return points


def soak_points(plan) -> list[int]:  # noqa: ANN001 - a Plan (no import circle)
    """Command indices in a wash where every well the wash fills holds liquid: its start
    when the wells still hold the liquid before it, and each cycle's first emptying draw
    once every well has had its whole fill (all its trips).  A wash buffer refill or a
    waste emptying there leaves the wells soaking, not standing dry (none inside a timed
    development)."""
    commands = plan.sequence.commands
    targets = _wash_targets(plan)
    points: list[int] = []
    taken = False  # a point already stands in this stretch of full wells
    for index, c, holding in _holding(commands):
        if c.step not in targets or not targets[c.step] <= holding:
            taken = False
            continue
        start = index == 0 or commands[index - 1].step != c.step
        # the first emptying draw: each well has had its whole fill (all its trips)
        emptying = isinstance(c, cmd.Aspirate) and isinstance(c.source, cmd.PlateWells)
        if not taken and (start or emptying):
            points.append(index)
            taken = True
    return points


def _wash_targets(plan) -> dict[int, set[str]]:  # noqa: ANN001 - a Plan
    """Wash step -> the plate wells it fills (washes inside a timed development left out)."""
    steps = plan.protocol.instrument
    developing = {s for sub, end in developments(plan.protocol) for s in range(sub, end + 1)}
    targets: dict[int, set[str]] = {}
    for c in plan.sequence.commands:
        if _plate_fill(c) and c.step is not None and c.step < len(steps) \
                and steps[c.step].op == "wash" and c.step not in developing:
            targets.setdefault(c.step, set()).update(c.dest.wells)  # type: ignore[attr-defined]
    return targets


def _holding(commands: list) -> Iterator[tuple[int, cmd.BaseModel, set[str]]]:
    """(index, command, plate wells holding liquid before it) along the sequence."""
    holding: set[str] = set()
    for index, c in enumerate(commands):
        yield index, c, holding
        if _plate_fill(c):
            holding.update(c.dest.wells)  # type: ignore[attr-defined]
        elif isinstance(c, cmd.Aspirate) and isinstance(c.source, cmd.PlateWells):
            holding.difference_update(c.source.wells)


def dry_stops(plan, events: list[tuple[int, Resource]]) -> list[str]:  # noqa: ANN001
    """One line per resource stop left inside a wash while wells it emptied wait for
    their next fill: those wells stand dry for as long as the user takes, which no
    clock of the plan can count, so the script header and the review say so."""
    targets = _wash_targets(plan)
    at: dict[int, list[Resource]] = {}
    for index, resource in events:
        at.setdefault(index, []).append(resource)
    lines = []
    for index, c, holding in _holding(plan.sequence.commands):
        if index not in at or c.step not in targets:
            continue
        order = plan.layout.plate.order()
        dry = sorted(targets[c.step] - holding, key=lambda w: order.get(w, 0))
        if not dry:
            continue
        for kind, key in at[index]:
            what = {"tips": f"replace the {key} tip racks", "waste": "empty the liquid waste"
                    }.get(kind, "refill the wash buffer")
            lines.append(
                f"step {c.step + 1} (wash): the robot stops to {what} while {len(dry)} "
                f"emptied well(s) ({', '.join(dry[:3])}{' ...' if len(dry) > 3 else ''}) wait "
                "for their next fill: they stand dry for as long as the pause takes, beyond "
                "the longest empty-well time of the run summary; load full racks and fill "
                "the wash reservoir before the wash, or wash fewer wells at a time")
    return lines


def _plate_fill(c: cmd.BaseModel) -> bool:
    return isinstance(c, cmd.Dispense) and isinstance(c.dest, cmd.PlateWells)


def place_stops(plan, walk_class):  # noqa: ANN001, ANN201 - Plan, the lowering class
    """Walk the plan with resource stops moved to the incubation before each, until stable.

    A moved stop that does not spare its stretch (the stretch needs more than a full
    resource, so the stop comes again) is taken back: it would only add a pause.  A wash
    buffer refill or a waste emptying that the incubation before cannot spare goes back to
    the last moment before it where the wells all hold liquid (:func:`soak_points`)
    instead of falling between a wash's cycles while the emptied wells wait."""
    commands = plan.sequence.commands
    points = safe_points(plan)
    soaks = soak_points(plan)
    inside = set()
    for point in points:  # the commands of each such incubation: a stop there is safe
        step = commands[point].step
        inside.update(i for i, c in enumerate(commands) if c.step == step)

    def safe(index: int, resource: Resource) -> bool:
        return index in inside or (resource[0] != "tips" and index in soaks)

    def stretch_end(point: int, resource: Resource) -> int:
        """Where the stretch a stop at ``point`` spares ends: the next incubation, or
        for a stop at a soak point the next point of either kind."""
        later = points + (soaks if point in soaks and resource[0] != "tips" else [])
        return min((p for p in later if p > point), default=len(commands))

    def candidates(index: int, resource: Resource) -> list[int]:
        before = [p for p in points if p < index][-1:]
        soak = [p for p in soaks if p < index][-1:] if resource[0] != "tips" else []
        return before + [p for p in soak if not before or p > before[0]]

    forced: dict[int, list[Resource]] = {}
    rejected: set[tuple[int, Resource]] = set()
    walk = walk_class(plan, forced)
    lowered = walk.run()
    for _ in range(MAX_PASSES):
        changed = False
        for point, resources in forced.items():
            for resource in list(resources):
                following = stretch_end(point, resource)
                if any(point < i < following and r == resource and not safe(i, r)
                       for i, r in walk.events):
                    resources.remove(resource)
                    rejected.add((point, resource))
                    changed = True
        for index, resource in walk.events:
            if safe(index, resource):
                continue
            for point in candidates(index, resource):
                if (point, resource) in rejected:
                    continue
                if resource not in forced.get(point, []):
                    forced.setdefault(point, []).append(resource)
                    changed = True
                break
        if not changed:
            break
        walk = walk_class(plan, forced)
        lowered = walk.run()
    return walk, lowered


def _additions(plan) -> dict[int, tuple[int, int]]:  # noqa: ANN001 - a Plan
    """Step -> (first, last) command index of its dispenses into the plate, for the
    dispense steps (an addition handed over to a wash counts from its first well)."""
    steps = plan.protocol.instrument
    spans: dict[int, tuple[int, int]] = {}
    for index, command in enumerate(plan.sequence.commands):
        step = command.step
        if step is None or step >= len(steps) or steps[step].op != "dispense":
            continue
        if isinstance(command, cmd.Dispense) and isinstance(command.dest, cmd.PlateWells):
            first, _ = spans.get(step, (index, index))
            spans[step] = (first, index)
    return spans


def refill_inside(plan, events: list[tuple[int, Resource]]) -> None:  # noqa: ANN001 - a Plan
    """Refuse a reagent refill left between the first and the last dispense of one addition,
    or between a substrate's first well and the end of its stop (its timed development):
    one line naming the step, the liquid, what one fill gives and what to change."""
    wash = plan.platform.reservoir.wash_position
    wash_key = plan.backend.position(wash) if wash <= len(plan.backend.positions) else None
    commands = plan.sequence.commands
    spans = _additions(plan)
    timed = []
    for substrate, end in developments(plan.protocol):
        if substrate in spans:
            last = max((i for i, c in enumerate(commands) if c.step == end), default=None)
            timed.append((spans[substrate][0], last or spans[substrate][1], substrate))
    for index, (kind, key) in events:
        if kind != "source" or key == wash_key:
            continue
        step = commands[index].step
        inside = step in spans and spans[step][0] < index <= spans[step][1]
        developing = next((s for first, last, s in timed if first < index <= last), None)
        if not inside and developing is None:
            continue
        raise CompileError(_refusal(plan, index, key, developing), step=step)


def _refusal(plan, index: int, key: tuple[str, str], developing: int | None) -> str:  # noqa: ANN001
    commands = plan.sequence.commands
    step = commands[index].step
    labware, well = key
    placement = plan.backend.labware[labware]
    position = getattr(commands[index], "source", None)
    liquid = plan.sequence.reservoirs.get(getattr(position, "position", 0), "the reagent")
    drawn = sum(c.volume_ul * max(n, 1) for c, n in zip(commands, head_channels(plan.sequence),
                                                        strict=True)
                if c.step == step and isinstance(c, cmd.Aspirate)
                and getattr(c.source, "position", None) == getattr(position, "position", None))
    full = placement.well_capacity_ul or 0.0
    wait = "" if developing is None else (
        ", while the substrate develops in the wells already filled" if developing == step
        else f", while step {developing + 1}'s substrate goes on developing")
    return (f"step {step + 1} (dispense): {liquid} in {placement.label or labware} {well} "
            f"runs out during this addition (it draws {drawn / 1000:g} mL; one fill gives "
            f"{(full - placement.dead_volume_ul) / 1000:g} mL above the "
            f"{placement.dead_volume_ul / 1000:g} mL dead volume) and no reservoir channel is "
            "free for the rest, so the robot would stop for a refill between the first and "
            f"the last well{wait}: run fewer wells, lower the volume, free a channel (fewer "
            "reagents; standards and samples in tubes) or use a larger reservoir")
