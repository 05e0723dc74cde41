"""A reagent larger than one reservoir channel: as many channels as it needs.

A 15 mL channel of a 12-well reservoir gives 14 mL (1 mL stays behind); a full plate at
200 µL draws 19.2 mL.  Refilling that channel at a pause in the middle of the addition
stops the robot between the first and the last column: a substrate goes on developing in
the first columns while the user pours for the rest, so the timed step is not the same
for every well.  A robot engineer gives the reagent a second channel instead, filled at
the start like the first: channel 1 serves the first draws, channel 2 the next, each loaded
with what it gives plus its dead volume, and the addition runs without a stop.

* :func:`reserve` (in the reservoir allocation, before the layout's liquids take the
  troughs left) gives each dispensed reagent the channels its demand needs, next to its
  first one where they are free, while enough positions stay for every other liquid;
* :func:`pick` (at every draw) takes the reagent's current channel while it has room,
  then the next; past the reserved ones, a free channel of the same labware.  When none is
  left the reagent stays in its channel, and the robot export refills it where the wells
  can wait or refuses the run (:mod:`plateflow.export.resources`).

The wash liquid keeps its one position (fed from a bottle or refilled during
incubations), and the layout's standards and samples keep theirs (tubes or source wells).
Capacities are the robot's labware where the platform has a backend (the platform's grid
says what the simulator may draw with refills), else the grid's.
"""

from __future__ import annotations

import math

from plateflow.compile.context import EPSILON, CompileContext
from plateflow.errors import PlateflowError
from plateflow.model.protocol import DispenseStep
from plateflow.model.quantities import resolve
from plateflow.simulate.sources import is_sample_well, source_well

__all__ = ["budget", "demands", "finish", "pick", "prune", "reserve", "usable", "where"]


def usable(ctx: CompileContext, position: int) -> float:
    """µL one fill of ``position`` gives (its capacity less its dead volume); asked of the
    platform once per position (every draw asks)."""
    room = ctx.fill_ul.get(position)
    if room is None:
        dead, capacity = source_well(ctx.platform, position)
        room = ctx.fill_ul[position] = capacity - dead
    return room


def _labware(ctx: CompileContext, position: int) -> tuple[str, tuple[object, ...]]:
    """(labware, kind) of a position: a backend labware key and its load name, capacity
    and dead volume (a STARlet's eight 60 mL troughs are one kind), else the grid's."""
    backend = ctx.platform.backend
    if backend is not None and 0 < position <= len(backend.positions):
        key = backend.position(position)[0]
        spot = backend.labware[key]
        return key, (spot.load_name, spot.well_capacity_ul, spot.dead_volume_ul)
    kind = "rack" if ctx.platform.reservoir.is_sample_well(position) else "troughs"
    return kind, (kind,)


def _spreadable(ctx: CompileContext, position: int, liquid: str) -> bool:
    """A reagent in a trough, not the wash liquid nor a layout liquid."""
    from plateflow.compile.reservoirs import liquid_key  # (reservoirs imports this module)

    if position == ctx.platform.reservoir.wash_position:
        return False
    if is_sample_well(ctx.platform, position):
        return False
    return liquid_key(liquid) not in _layout_keys(ctx)


def _layout_keys(ctx: CompileContext) -> frozenset[str]:
    """The keys of the layout's own liquids, read off its wells once per compilation (every
    reagent's channel reservation asks, and a 1536-well layout has 1536 wells)."""
    from plateflow.compile.reservoirs import liquid_key

    if ctx.layout_keys is None:
        ctx.layout_keys = frozenset(liquid_key(item.liquid()) for item in ctx.layout.wells
                                    if item.liquid())
    return ctx.layout_keys


def demands(ctx: CompileContext) -> dict[str, tuple[float, float]]:
    """Liquid key -> (µL its dispenses draw, µL of its largest single draw).

    A step whose volume or wells are wrong counts nothing here: the dispense itself
    refuses it, naming its step, when it is compiled."""
    from plateflow.compile.reservoirs import liquid_key

    heads = ctx.platform.handlers.liquid_handler.heads
    widest = max((h.channels for h in heads), default=1)
    tip = ctx.platform.tips.capacity_ul
    out: dict[str, tuple[float, float]] = {}
    saved = ctx.step
    for index, step in enumerate(ctx.protocol.instrument):
        if not isinstance(step, DispenseStep) or step.from_layout:
            continue
        try:
            volume = resolve(step.volume_ul) or 0.0
            ctx.step = index
            wells = len(ctx.select(step.target))
        except PlateflowError:
            continue
        finally:
            ctx.step = saved
        key = liquid_key(step.reagent)
        total, largest = out.get(key, (0.0, 0.0))
        trip = volume / max(1, math.ceil(volume / tip - EPSILON))  # liquid.trips' size
        out[key] = (total + volume * wells, max(largest, trip * widest))
    return out


def channels_needed(ctx: CompileContext, position: int, demand: float, largest: float) -> int:
    """How many fills of ``position``'s kind ``demand`` takes, each channel's last draw
    not split (so each gives at least its usable volume less one draw)."""
    room = usable(ctx, position)
    if room <= EPSILON or demand <= room + EPSILON:
        return 1
    per_channel = room - largest if room - largest > EPSILON else room
    return max(1, math.ceil((demand - EPSILON) / per_channel))


def _neighbours(ctx: CompileContext, position: int, free: list[int]) -> list[int]:
    """Free troughs like ``position``'s: of its labware first, nearest first (after it,
    then before it), then of other labware of its kind."""
    labware, kind = _labware(ctx, position)
    alike = [(p, _labware(ctx, p)) for p in free if not is_sample_well(ctx.platform, p)]
    same = [(p, lw) for p, (lw, k) in alike if k == kind]
    return [p for p, lw in sorted(same, key=lambda item: (
        item[1] != labware, abs(item[0] - position), item[0] < position))]


def _contiguous(ctx: CompileContext, position: int, near: list[int]) -> list[int]:
    """Of ``near`` (free troughs like ``position``'s), those that continue it without a gap on
    its labware: after it first, then before it."""
    labware, _ = _labware(ctx, position)
    free = {p for p in near if _labware(ctx, p)[0] == labware}
    after = []
    step = position + 1
    while step in free:
        after.append(step)
        step += 1
    before = []
    step = position - 1
    while step in free:
        before.append(step)
        step -= 1
    return after + before


def budget(ctx: CompileContext, free: list[int], pending: list[tuple[bool, bool]]) -> int:
    """How many extra channels the allocation may give, of ``free`` positions, while every
    liquid still to place keeps one: ``pending`` says per liquid (layout liquid, needs a
    trough).  Reagents take troughs; a layout liquid takes a tube or source well while one
    is free (a robot's tubes count, though its compiler grid does not know them)."""
    troughs = sum(1 for p in free if not is_sample_well(ctx.platform, p))
    tubes = len(free) - troughs
    reagents = sum(1 for like, _ in pending if not like)
    fixed = sum(1 for like, trough in pending if like and trough)
    loose = len(pending) - reagents - fixed
    return min(len(free) - len(pending), troughs - reagents - fixed - max(0, loose - tubes))


def reserve(ctx: CompileContext, position: int, liquid: str, free: list[int], allowed: int,
            wanted: dict[str, tuple[float, float]]) -> int:
    """Give ``liquid`` (at ``position``) the extra channels its demand needs from ``free``
    (removed from it), at most ``allowed`` (see :func:`budget`); returns how many."""
    from plateflow.compile.reservoirs import liquid_key

    demand, largest = wanted.get(liquid_key(liquid), (0.0, 0.0))
    if not demand or not _spreadable(ctx, position, liquid):
        return 0
    needed = channels_needed(ctx, position, demand, largest) - 1
    extra = max(0, min(allowed, needed))
    near = _neighbours(ctx, position, free)
    # only the free troughs next to each other from ``position`` on: a channel past a
    # trough another liquid holds would stand apart from the first (the estimate above may
    # ask one channel too many; a draw that does run past them takes a spare then: pick)
    run = _contiguous(ctx, position, near)
    taken = run[:extra]
    near = taken + [p for p in near if p not in taken]
    # The channels the budget cannot promise (the liquids still to place may need them)
    # go to the back of the queue: the others take troughs further off first, so a draw
    # that later runs past the first channel (:func:`pick`) finds its neighbour free and
    # the reagent's channels stand side by side, filled together.
    for held in near[extra:needed]:
        free.remove(held)
        free.append(held)
    chain = ctx.channels.setdefault(position, [position])
    for spare in sorted(taken):
        free.remove(spare)
        chain.append(spare)
        ctx.reservoirs[spare] = liquid
    return len(taken)


def pick(ctx: CompileContext, position: int, liquid: str, need: float) -> int:
    """The channel of ``liquid`` (first channel ``position``) a draw of ``need`` µL
    comes from: the current one while it has room, then the next, then a free one of the
    same labware; the last one when none is left (a refill, or the capacity error)."""
    if position in ctx.one_channel:
        return position
    chain = ctx.channels.get(position)
    if chain is None:
        if not _spreadable(ctx, position, liquid):
            ctx.one_channel.add(position)
            return position
        chain = ctx.channels[position] = [position]
    at = ctx.channel_at.get(position, 0)
    while not _fits(ctx, chain[at], need):
        if at + 1 < len(chain):
            at += 1
            continue
        spare = _spare(ctx, chain[at], need)
        if spare is None:
            break
        chain.append(spare)
        ctx.reservoirs[spare] = liquid
        if position in ctx.late_loads:  # loaded with its first channel, at the same pause
            ctx.late_loads[spare] = ctx.late_loads[position]
        at += 1
    ctx.channel_at[position] = at
    return chain[at]


def _fits(ctx: CompileContext, position: int, need: float) -> bool:
    return ctx.drawn.get(position, 0.0) + need <= usable(ctx, position) + EPSILON


def _spare(ctx: CompileContext, position: int, need: float) -> int | None:
    wash = ctx.platform.reservoir.wash_position
    free = [p for p in range(1, ctx.platform.reservoir.positions + 1)
            if p not in ctx.reservoirs and p != wash]
    return next((p for p in _neighbours(ctx, position, free) if need <= usable(ctx, p)), None)


def where(chain: list[int]) -> str:
    """``position 4`` or ``positions 4 and 5`` (a person's list of the channels)."""
    if len(chain) == 1:
        return f"position {chain[0]}"
    return "positions " + ", ".join(map(str, chain[:-1])) + f" and {chain[-1]}"


def prune(ctx: CompileContext) -> None:
    """Drop reserved channels no draw used (the estimate allows for whole draws), also
    from the load pause that named them."""
    for chain in ctx.channels.values():
        before = where(chain)
        for spare in chain[1:]:
            if not ctx.drawn.get(spare):
                chain.remove(spare)
                ctx.reservoirs.pop(spare, None)
                ctx.late_loads.pop(spare, None)
        after = where(chain)
        if after == before:
            continue
        for index, command in enumerate(ctx.commands):
            message = getattr(command, "message", None)
            if isinstance(message, str) and f"reservoir {before} " in message:
                ctx.commands[index] = command.model_copy(update={
                    "message": message.replace(f"reservoir {before} ", f"reservoir {after} ")})
        for index, note in enumerate(ctx.assumptions):
            if f"into {before} " in note.message:
                ctx.assumptions[index] = note.model_copy(update={
                    "message": note.message.replace(f"into {before} ", f"into {after} ")})


def finish(ctx: CompileContext) -> None:
    """After the last step: drop unused reserved channels and say, at the step whose draws
    first take a second channel, where the reagent stands and why."""
    prune(ctx)
    saved = ctx.step
    for first, chain in ctx.channels.items():
        if len(chain) < 2:
            continue
        step = next((c.step for c in ctx.commands if getattr(c, "op", "") == "ASPIRATE"
                     and getattr(c.source, "position", None) == chain[1]), None)
        if step is None:
            continue
        ctx.step = step
        liquid = ctx.reservoirs[first]
        total = sum(ctx.drawn.get(p, 0.0) for p in chain)
        dead, capacity = source_well(ctx.platform, first)
        ctx.assume("channels", len(chain), "",
                   f"{liquid}: the run draws {total / 1000:g} mL, more than one "
                   f"{capacity / 1000:g} mL position gives above its "
                   f"{dead / 1000:g} mL dead volume, so it is loaded into {where(chain)} "
                   "(each with what it gives plus its dead volume; the first serves the "
                   "first draws): the addition runs without a refill",
                   source="platform limit")
    ctx.step = saved
