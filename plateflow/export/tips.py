"""Which tip rack spot each pick-up uses on a real robot.

plateflow's compiler decides *when* tips are picked up and dropped (tier 3, the tip
policy); the robot decides *where* they come from.  Each pipette gets racks of its
own, because an 8-channel pipette needs a full column and would pick up too few tips
from a column a single-channel pipette has started.  When a pipette's racks are
empty the user swaps them for full ones at a pause.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from plateflow.errors import PlatformError
from plateflow.export.heads import head_selections
from plateflow.model.backend import BackendSpec, PipetteSet
from plateflow.model.commands import CommandSequence, Install
from plateflow.model.platform import Platform

RACK_ROWS = "ABCDEFGH"
RACK_COLUMNS = 12


@dataclass
class RackPlan:
    """The racks each pipette uses, from how many pick-ups the run needs."""

    racks: dict[str, list[int]]


def plan_racks(
    needs: dict[str, tuple[int, int]], locations: list[str], platform_id: str,
    partial: dict[str, list[int]] | None = None,
    multichannel: list[int] | None = None,
) -> RackPlan:
    """Share the rack locations between pipettes.

    ``needs`` maps a pipette name to (channels, pick-ups).  Every pipette that picks up
    tips gets at least one rack; the others go where they save the most rack swaps.
    ``partial`` maps a pipette that picks up partial columns to the location indices it
    may do that from: it gets one of them first.  ``multichannel`` (None: all) are the
    location indices a multi-channel pipette may take tips from at all.
    """
    users = [(name, ch, count) for name, (ch, count) in needs.items() if count > 0]
    if len(users) > len(locations):
        raise PlatformError(
            f"platform {platform_id}: {len(users)} pipettes need tips but the deck has "
            f"{len(locations)} tip rack location(s): add one under backend.tip_locations"
        )
    channels = {name: ch for name, ch, _ in users}

    def may_use(name: str, index: int) -> bool:
        return multichannel is None or channels[name] == 1 or index in multichannel

    racks: dict[str, list[int]] = {name: [] for name, _, _ in users}
    free = list(range(len(locations)))
    for name, allowed in (partial or {}).items():
        choice = next((n for n in free if n in allowed and name in racks
                       and may_use(name, n)), None)
        if name in racks and choice is not None:
            racks[name].append(choice)
            free.remove(choice)
    # The pipettes with fewer places to go choose first (a multi-channel one on the OT-2).
    for name, _, _ in sorted(users, key=lambda u: sum(may_use(u[0], n) for n in free)):
        if not racks[name]:
            choice = next((n for n in free if may_use(name, n)), None)
            if choice is None:
                raise PlatformError(
                    f"platform {platform_id}: no tip rack location is left for {name} "
                    "(backend.multichannel_tip_locations): add one it may use")
            racks[name].append(choice)
            free.remove(choice)

    def racks_needed(channels: int, count: int) -> int:
        per_rack = RACK_COLUMNS if channels > 1 else RACK_COLUMNS * len(RACK_ROWS)
        return -(-count // per_rack)

    while free:
        # The pipette that would otherwise swap racks most often gets the next one.
        shortfall = [
            (racks_needed(ch, count) - len(racks[name]), name) for name, ch, count in users
            if may_use(name, free[0])
        ]
        short, name = max(shortfall, default=(0, ""))
        if short <= 0:
            break
        racks[name].append(free.pop(0))
    return RackPlan(racks=racks)


@dataclass
class TipCursor:
    """Hands out tip spots for one pipette, column by column as the robot expects.

    A multi-channel pipette takes whole columns from the front of its racks; a partial
    pickup (fewer nozzles, Opentrons' H1 nozzle first) takes a column's tips from the
    back row (A) forward, the idle nozzles behind them over empty spots or beyond the rack,
    in columns from the back of the racks (``partial_racks`` only, the
    racks where the idle nozzles stay over the deck), so that a full pickup never lands
    on a started column.
    """

    channels: int
    racks: list[int]
    used: int = 0
    swaps: int = field(default=0)
    partial_racks: list[int] | None = None
    taken: set[int] = field(default_factory=set)
    """Column slots (rack position * 12 + column) a multi-channel pickup has started."""
    partial_column: int | None = None
    rows_left: int = 0

    @property
    def capacity(self) -> int:
        per_rack = RACK_COLUMNS if self.channels > 1 else RACK_COLUMNS * len(RACK_ROWS)
        return per_rack * len(self.racks)

    def _free_columns(self, partial: bool) -> list[int]:
        allowed = [n for n, rack in enumerate(self.racks)
                   if not partial or self.partial_racks is None or rack in self.partial_racks]
        return [n * RACK_COLUMNS + c for n in allowed for c in range(RACK_COLUMNS)
                if n * RACK_COLUMNS + c not in self.taken]

    def exhausted(self, nozzles: int | None = None) -> bool:
        """Whether the next pickup (``nozzles`` of a multi-channel pipette) finds no tips."""
        if self.channels == 1:
            return self.used >= self.capacity
        if nozzles is not None and nozzles < self.channels:
            return self.rows_left < nozzles and not self._free_columns(True)
        return not self._free_columns(False)

    def swap(self) -> None:
        """The user replaced every rack of this pipette with a full one."""
        self.used = 0
        self.swaps += 1
        self.taken.clear()
        self.partial_column, self.rows_left = None, 0

    def take(self, nozzles: int | None = None) -> tuple[int, tuple[str, ...]]:
        """(rack index, tip spots) for the next pick-up; call :meth:`swap` when exhausted."""
        if self.channels > 1:
            if nozzles is not None and nozzles < self.channels:
                return self._take_partial(nozzles)
            slot = self._free_columns(False)[0]
            self.taken.add(slot)
            self.used += 1
            rack, column = divmod(slot, RACK_COLUMNS)
            return self.racks[rack], tuple(f"{row}{column + 1}"
                                           for row in RACK_ROWS[: self.channels])
        rack, index = divmod(self.used, RACK_COLUMNS * len(RACK_ROWS))
        column, row = divmod(index, len(RACK_ROWS))
        self.used += 1
        return self.racks[rack], (f"{RACK_ROWS[row]}{column + 1}",)

    def _take_partial(self, nozzles: int) -> tuple[int, tuple[str, ...]]:
        if self.partial_column is None or self.rows_left < nozzles:
            self.partial_column = self._free_columns(True)[-1]
            self.taken.add(self.partial_column)
            self.rows_left = len(RACK_ROWS)
        rack, column = divmod(self.partial_column, RACK_COLUMNS)
        # From the back row forward: the H1 nozzle leads, so the idle nozzles hang behind the
        # tips taken (off the rack, or over spots already empty), never over a full spot
        first = len(RACK_ROWS) - self.rows_left
        rows = RACK_ROWS[first: first + nozzles]
        self.rows_left -= nozzles
        return self.racks[rack], tuple(f"{row}{column + 1}" for row in rows)


def tip_cursors(sequence: CommandSequence, pipettes: PipetteSet, backend: BackendSpec,
                platform_id: str) -> tuple[RackPlan, dict[str, TipCursor]]:
    """The racks each pipette of ``pipettes`` gets for ``sequence`` and a cursor for each.

    Pick-ups are counted per pipette (a pickup of parked tips takes none); a pipette that
    picks up partial columns gets a rack where that is allowed.
    """
    needs: dict[str, tuple[int, int]] = {}
    seen: set[tuple[int, ...]] = set()
    partial: set[str] = set()
    for command, (channels, by_name) in zip(sequence.commands, head_selections(sequence),
                                            strict=True):
        if isinstance(command, Install) and tuple(command.tips) not in seen:
            seen.add(tuple(command.tips))
            spec = pipettes.for_head(channels, by_name)
            if spec is None:
                raise PlatformError(f"platform {platform_id}: no {channels}-channel pipette "
                                    f"in set {pipettes.label!r}")
            if channels < spec.channels:
                partial.add(spec.name)  # a partial pickup: a column of its own
            count = needs.get(spec.name, (spec.channels, 0))[1]
            needs[spec.name] = (spec.channels, count + 1)
    locations = backend.tip_locations
    allowed = [n for n, spot in enumerate(locations)
               if backend.partial_tip_locations is None
               or spot in backend.partial_tip_locations]
    if partial and not allowed:
        raise PlatformError(f"platform {platform_id}: no tip rack location allows a partial "
                            "tip pickup (backend.partial_tip_locations)")
    multichannel = backend.multichannel_tip_locations
    racks = plan_racks(needs, locations, platform_id,
                       partial={name: allowed for name in partial},
                       multichannel=None if multichannel is None else
                       [n for n, spot in enumerate(locations) if spot in multichannel])
    cursors = {name: TipCursor(channels=needs[name][0], racks=indices,
                               partial_racks=allowed if name in partial else None)
               for name, indices in racks.racks.items()}
    return racks, cursors


def tip_rack_lines(sequence: CommandSequence, platform: Platform) -> dict[str, str]:
    """By tip type (``300 µL tip``, as the simulator counts them): the racks a robot script
    loads for it, where, for which pipette, and the full racks swapped in at pauses.

    Empty for a platform without a robot backend or a sequence made for no pipette set.
    """
    backend = platform.backend
    pipettes = next((p for p in backend.pipette_sets if p.label == sequence.pipettes),
                    None) if backend is not None else None
    if backend is None or pipettes is None:
        return {}
    try:
        plan, cursors = tip_cursors(sequence, pipettes, backend, platform.id)
    except PlatformError:
        return {}  # the export refuses the deck with this reason; the BOM counts the tips
    spots: set[tuple[int, ...]] = set()
    for command, (channels, by_name) in zip(sequence.commands, head_selections(sequence),
                                            strict=True):
        if isinstance(command, Install) and tuple(command.tips) not in spots:
            spots.add(tuple(command.tips))  # parked tips go back to their spots
            spec = pipettes.for_head(channels, by_name)
            assert spec is not None  # tip_cursors refused a missing pipette
            cursor = cursors[spec.name]
            nozzles = len(command.tips) if len(command.tips) < spec.channels else None
            if cursor.exhausted(nozzles):
                cursor.swap()
            cursor.take(nozzles)
    lines: dict[str, list[str]] = {}
    for name, indices in plan.racks.items():
        spec = next(p for p in pipettes.pipettes if p.name == name)
        kind = f"{min(spec.max_ul, pipettes.tip_capacity_ul):g} µL tip"
        slots = ", ".join(backend.tip_locations[n] for n in indices)
        swaps = cursors[name].swaps
        count = f"{len(indices)} rack" + ("s" if len(indices) > 1 else "")
        text = (f"{count} {spec.tip_rack} in slot {slots} for {name}"
                + (f", swapped for full ones {swaps} time(s) at a pause "
                   f"({len(indices) * (swaps + 1)} racks in all)" if swaps else ""))
        lines.setdefault(kind, []).append(text)
    return {kind: "; ".join(texts) for kind, texts in lines.items()}
