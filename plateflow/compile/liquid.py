"""Tier 2 of the compiler: dispense and transfer (rules 2.1, 2.4), the shared pieces.

* dispense: ASPIRATE(reservoir) -> DISPENSE(plate) per group;
* remove: see :mod:`plateflow.compile.removal` (with its interleaving over cells);
* wash: see :mod:`plateflow.compile.wash`;
* transfer: ASPIRATE(source wells) -> DISPENSE(target wells), then MIX if asked.

A volume above the tip's capacity is split into equal trips.  Volumes are per
well (per channel); hedged amounts become one number through ``resolve()``.  A dispense
or transfer without a volume is an error.
"""

from __future__ import annotations

import math
from collections import defaultdict

from plateflow.assays.cell_liquids import is_cell_liquid
from plateflow.compile import rules, tips
from plateflow.compile.care import load_before
from plateflow.compile.channels import pick
from plateflow.compile.context import EPSILON, CompileContext
from plateflow.compile.drops import placement
from plateflow.compile.grouping import (
    group_wells,
    head_axis,
    head_stride,
    is_head_group,
    plan_blocks,
    too_small_for,
)
from plateflow.compile.manual import dispense_by_hand
from plateflow.compile.mixing import fresh_tips, mix_group
from plateflow.compile.reservoirs import layout_liquids, liquid_key
from plateflow.compile.transport import ready_to_pipette
from plateflow.errors import LayoutError, PlatformError
from plateflow.model.commands import (
    Aspirate,
    Dispense,
    Mix,
    PlateWells,
    ReservoirPosition,
    SolutionWaste,
)
from plateflow.model.layout import WellRole
from plateflow.model.platform import Head
from plateflow.model.protocol import DispenseStep, TransferStep
from plateflow.model.quantities import Range, resolve
from plateflow.model.selection import names_wells

_WASTE = SolutionWaste()
"""One shared instance: commands never mutate their locations."""


def trips(volume: float, capacity: float) -> list[float]:
    """Split a per-channel volume into the fewest equal trips that fit in a tip."""
    count = max(1, math.ceil(volume / capacity - EPSILON))
    return [volume / count] * count


def required_volume(ctx: CompileContext, value: float | Range | None, what: str,
                    example: str) -> float:
    """The step's volume in µL, or a CompileError saying it is missing or not positive.

    An assay volume is chemistry, so a missing one is never defaulted: the error asks for
    it with ``example``, a sentence the text could say.
    """
    volume = resolve(value)
    if volume is None:
        raise ctx.fail(f"no {what} is given: state the volume in the text, e.g. '{example}' "
                       "(assay volumes are never assumed)")
    if volume <= 0:
        raise ctx.fail(f"the {what} is {volume:g} µL: it must be more than 0")
    return volume


def _short(reagent: str) -> str:
    """A reagent name short enough for an example sentence."""
    return reagent if reagent and len(reagent) <= 40 else "the reagent"


def head_blocks(ctx: CompileContext, wells: list[str], volume: float | None = None
                ) -> list[tuple[Head, list[list[str]]]]:
    """Head blocks for ``wells``; a ``volume`` too small for the wide head goes to singles."""
    # ELISA steps target the same wells again and again (every wash, every reagent), and
    # the grouping depends on nothing else: plan each well set once per compilation.
    wide = ctx.platform.handlers.liquid_handler.widest_head()
    # No partial tip pickup in a wash: its fill and emptying tips alternate every cycle,
    # and a partial nozzle layout cannot park tips in the rack (fresh ones every cycle).
    partial = bool(ctx.protocol.instrument) and ctx.protocol.instrument[ctx.step].op != "wash"
    key = (tuple(wells), too_small_for(wide, volume), partial)
    blocks = ctx.blocks.get(key)
    if blocks is None:
        try:
            blocks = ctx.blocks[key] = plan_blocks(wells, ctx.platform, ctx.layout.plate,
                                                   volume, partial=partial)
        except PlatformError as exc:
            raise ctx.fail(str(exc)) from None
    return blocks


def one_tip_blocks(ctx: CompileContext, blocks: list[tuple[Head, list[list[str]]]]
                   ) -> list[tuple[Head, list[list[str]]]]:
    """The same wells for the 1-channel head, well by well: a rack well takes one tip."""
    if all(head.channels == 1 for head, _ in blocks):
        return blocks
    single = ctx.platform.handlers.liquid_handler.single_head()
    if single is None:
        raise ctx.fail(f"platform {ctx.platform.id} has no 1-channel head to draw from its "
                       "sample rack: map this liquid to a trough in the protocol's reservoir map")
    return [(single, [[well] for _, groups in blocks for group in groups for well in group])]


def check_fill(ctx: CompileContext, wells: list[str], volume: float) -> None:
    capacity = ctx.well_capacity
    for well in wells:
        after = ctx.volume(well) + volume
        if after > capacity + EPSILON:
            raise ctx.fail(
                f"well {well} would hold {after:g} µL, more than a {ctx.plate_size}-well "
                f"plate's {capacity:g} µL: lower the volume or remove liquid first")


def draw_from(ctx: CompileContext, position: int, liquid: str, volume: float, channels: int,
          rule: str) -> None:
    """ASPIRATE from a reservoir position (or the next channel of its liquid, once it has
    given what one fill holds: :func:`plateflow.compile.channels.pick`), refusing to draw
    more than it can be loaded with."""
    position = pick(ctx, position, liquid, volume * channels)
    drawn = ctx.drawn.get(position, 0.0) + volume * channels
    limits = ctx.grid_limits.get(position)
    if limits is None:  # asked of the platform once per position, not at each draw
        grid = ctx.platform.reservoir
        limits = ctx.grid_limits[position] = (grid.capacity(position),
                                              grid.dead_volume(position))
    capacity, dead = limits
    if drawn + dead > capacity + EPSILON:
        grid = ctx.platform.reservoir
        raise ctx.fail(
            f"reservoir {position} ({grid.place(position)}, {liquid}) would have to hold "
            f"{drawn + dead:g} µL with its dead volume, more than its {capacity:g} µL, and no "
            "free position is left to take the rest: lower the volumes, use fewer reagents "
            "or split the run")
    ctx.drawn[position] = drawn
    source = ctx.sources.get(position)
    if source is None:  # one shared instance per position: commands never mutate locations
        source = ctx.sources[position] = ReservoirPosition(position=position)
    ctx.aspirate(rule, source, volume, liquid)


def to_waste(ctx: CompileContext, volume: float, channels: int, rule: str) -> None:
    ctx.waste += volume * channels
    capacity = ctx.platform.solution_waste_capacity_ul
    if ctx.waste > capacity + EPSILON:
        raise ctx.fail(f"the solution waste would overflow ({ctx.waste:g} of {capacity:g} µL): "
                       "split the run")
    ctx.dispense(rule, _WASTE, volume)


def empty_group(ctx: CompileContext, group: list[str], volume: float, rule: str,
           plate: PlateWells | None = None) -> None:
    """Take ``volume`` out of every well of ``group`` into the solution waste."""
    plate = plate or ctx.plate(group)
    for part in trips(volume, ctx.active_capacity()):
        ctx.aspirate(rule, plate, part)
        to_waste(ctx, part, len(group), rule)
    ctx.take_each(group, volume)


def dispense(ctx: CompileContext, step: DispenseStep) -> None:
    """Rule 2.1: one liquid (or, from the layout, each well's own liquid) into the wells.

    A from-layout dispense the user does by hand (``ctx.samples_by_hand``) becomes a
    PAUSE (:mod:`plateflow.compile.manual`).
    """
    volume = required_volume(ctx, step.volume_ul, "dispense volume",
                             f"Add 100 µL of {_short(step.reagent)} to each well")
    wells = ctx.select(step.target)
    if step.from_layout and step.target == "sample_like" and ctx.given_own:
        wells = [w for w in wells if w not in ctx.given_own]
    elif not step.from_layout and names_wells(step.target):
        _note_given_own(ctx, wells)
    check_fill(ctx, wells, volume)
    twins = ctx.twins.get(ctx.step)  # each well from the same well of a source plate
    if step.from_layout and ctx.samples_by_hand and twins is None:
        dispense_by_hand(ctx, wells, volume)
        return
    liquids = layout_liquids(ctx, wells) if step.from_layout else {step.reagent: wells}
    ready_to_pipette(ctx)
    load_before(ctx, step)  # a reagent kept cold or dark comes onto the deck only now
    if twins is None:
        sources = [(liquid, targets, ctx.positions[liquid_key(liquid)])
                   for liquid, targets in liquids.items()]
    else:  # one well at a time, in plate order, never two wells from one source
        of = {w: liquid for liquid, targets in liquids.items() for w in targets}
        sources = [(of[w], [w], twins[w]) for w in wells if w in of]
    for liquid, targets, position in sources:
        blocks = head_blocks(ctx, targets, volume)
        if ctx.platform.reservoir.is_sample_well(position):  # tube or source well
            blocks = one_tip_blocks(ctx, blocks)
        for head, groups in blocks:
            # (a source well of its own is a liquid of its own: never one tip for two)
            tips.begin_block(ctx, head, liquid if twins is None else f"{liquid} @{position}")
            contact = False  # the tips touched a well's contents: fresh ones to draw again
            for index, group in enumerate(groups):
                if index:
                    tips.between_groups(ctx, head, liquid)
                    if step.mix_cycles or contact:  # never back to the reservoir after
                        fresh_tips(ctx, head, liquid)  # a mix or a contact dispense
                        contact = False
                # Into liquid the tip goes no lower than the top of the well, so that it
                # comes back to the source clean (a later trip lands on the first one);
                # so into emptied (washed) wells too: they keep a film of what they held.
                above = any(ctx.volume(w) > EPSILON or w in ctx.touched for w in group)
                if above:
                    tips.dirty(ctx, head)  # 'reuse' keeps only tips that met empty wells
                plate = ctx.plate(group)
                for part in trips(volume, ctx.capacity(head)):
                    if contact:  # a trip after a contact dispense (tips of a few µL)
                        fresh_tips(ctx, head, liquid)
                        tips.dirty(ctx, head)
                    draw_from(ctx, position, liquid, part, len(group), rules.DISPENSE)
                    # A drop too small to fall off the tip: touched off, or in contact.
                    top, touch_off = placement(ctx, head, group, part, above)
                    ctx.dispense(rules.DISPENSE, plate, part, top, touch_off)
                    contact = above and not top
                    if contact:
                        tips.dirty(ctx, head)
                    above = True
                ctx.add_each(group, volume)
                mix_group(ctx, head, group, step.mix_cycles, step.mix_volume_ul)
            tips.end_block(ctx, head)
    if not step.from_layout and is_cell_liquid(step.reagent or ""):
        ctx.over_cells.update(wells)  # the run seeded them: emptied gently from now on


def _note_given_own(ctx: CompileContext, wells: list[str]) -> None:
    """Blank and control wells that a reservoir dispense named (not the whole plate, nor
    "every well except ...") have their liquid: remember them for the layout dispense."""
    for well in wells:
        entry = ctx.layout.get(well)
        if entry is not None and entry.role in (WellRole.BLANK, WellRole.CONTROL):
            ctx.given_own.add(well)


def blocks_by_volume(ctx: CompileContext, wells: list[str], volumes: dict[str, float]
               ) -> list[tuple[Head, list[list[str]]]]:
    """Head blocks for wells that may hold different volumes (a group needs one volume)."""
    classes: dict[float, list[str]] = defaultdict(list)
    for well in wells:
        classes[round(volumes[well], 6)].append(well)
    blocks: dict[str, tuple[Head, list[list[str]]]] = {}
    for members in classes.values():
        for head, groups in head_blocks(ctx, members, volumes[members[0]]):
            blocks.setdefault(head.name, (head, []))[1].extend(groups)
    # Widest head first, as for a single liquid.
    return sorted(blocks.values(), key=lambda block: -block[0].channels)


def _transfer_groups(ctx: CompileContext, pairs: list[tuple[str, str]], volume: float
                     ) -> list[tuple[Head, list[tuple[list[str], list[str]]]]]:
    """Pair groups for the widest head where both sources and targets line up, else singles.

    A serial chain (A1->A2, A2->A3 ... across columns) is grouped stage by stage: a stage
    ends where a pair draws from a well an earlier pair of it filled, so the 8-channel head
    moves a whole column one step and the order of the chain is kept.
    """
    targets_so_far: set[str] = set()
    for cut, (source, target) in enumerate(pairs):
        if source in targets_so_far:
            return (_transfer_groups(ctx, pairs[:cut], volume)
                    + _transfer_groups(ctx, pairs[cut:], volume))
        targets_so_far.add(target)
    handler = ctx.platform.handlers.liquid_handler
    wide, single = handler.widest_head(), handler.single_head()
    sources = {s for s, _ in pairs}
    chained = any(t in sources for _, t in pairs)
    plate = ctx.layout.plate
    stride = head_stride(wide, ctx.platform, plate.size) if wide.channels > 1 else None
    multi: list[tuple[list[str], list[str]]] = []
    rest = list(pairs)
    distinct = len({s for s, _ in pairs}) == len(pairs) == len({t for _, t in pairs})
    fits = not too_small_for(wide, volume) or single is None or too_small_for(single, volume)
    if stride is not None and not chained and distinct and fits:
        target_of = dict(pairs)
        axis = head_axis(wide)
        taken: set[str] = set()
        for group in group_wells([s for s, _ in pairs], wide.channels, plate=plate, axis=axis,
                                 stride=stride):
            if len(group) != wide.channels:
                continue
            targets = [target_of[s] for s in group]
            if is_head_group(targets, plate, axis, stride):
                multi.append((group, targets))
                taken.update(group)
        rest = [(s, t) for s, t in pairs if s not in taken]
    blocks: list[tuple[Head, list[tuple[list[str], list[str]]]]] = []
    if multi:
        blocks.append((wide, multi))
    if rest:
        head = wide if wide.channels == 1 else single
        if head is None:
            raise ctx.fail(f"platform {ctx.platform.id} has no 1-channel head for the "
                           "transfers that do not form whole groups")
        blocks.append((head, [([s], [t]) for s, t in rest]))
    return blocks


def transfer(ctx: CompileContext, step: TransferStep) -> None:
    """Rule 2.4: ``sources[i]`` -> ``targets[i]``, fresh tips per group, in the given order."""
    volume = required_volume(ctx, step.volume_ul, "transfer volume",
                             "Transfer 50 µL from A1 to A2")
    if not step.sources or len(step.sources) != len(step.targets):
        raise ctx.fail(
            f"a transfer needs as many source wells as target wells (got {len(step.sources)} "
            f"and {len(step.targets)}): list them pairwise, e.g. A1->B1")
    pairs = list(zip(_checked(ctx, step.sources), _checked(ctx, step.targets), strict=True))
    # Check the chain in order, as the robot will run it.
    shadow = dict(ctx.volumes)
    for source, target in pairs:
        if source == target:
            raise ctx.fail(f"well {source} is both source and target of one transfer")
        have = shadow.get(source, 0.0)
        if have + EPSILON < volume:
            raise ctx.fail(f"well {source} holds {have:g} µL at this step, less than the "
                           f"{volume:g} µL to transfer: fill it first or lower the volume")
        shadow[source] = have - volume
        shadow[target] = shadow.get(target, 0.0) + volume
        if shadow[target] > ctx.well_capacity + EPSILON:
            raise ctx.fail(f"well {target} would hold {shadow[target]:g} µL, more than its "
                           f"{ctx.well_capacity:g} µL")
    ready_to_pipette(ctx)
    for head, groups in _transfer_groups(ctx, pairs, volume):
        tips.select_head(ctx, head)
        for sources, targets in groups:
            tips.begin_block(ctx, head, f"transfer {','.join(sources)}")
            tips.dirty(ctx, head)
            for part in trips(volume, ctx.capacity(head)):
                ctx.emit(Aspirate, rules.TRANSFER, source=ctx.plate(sources),
                         volume_ul=part)
                ctx.emit(Dispense, rules.TRANSFER, dest=ctx.plate(targets),
                         volume_ul=part)
            for source, target in zip(sources, targets, strict=True):
                ctx.take(source, volume)
                ctx.add(target, volume)
            if step.mix_cycles:
                stated = resolve(step.mix_volume_ul) if step.mix_volume_ul is not None else None
                mix_volume = min(float(stated) if stated else volume, ctx.capacity(head))
                ctx.emit(Mix, rules.TRANSFER, location=ctx.plate(targets),
                         volume_ul=mix_volume, cycles=step.mix_cycles)
            tips.eject(ctx, head)


def _checked(ctx: CompileContext, wells: list[str]) -> list[str]:
    try:
        return [ctx.layout.plate.normalize(w) for w in wells]
    except LayoutError as exc:
        raise ctx.fail(str(exc)) from None
