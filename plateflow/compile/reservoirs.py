"""Which reservoir position holds which liquid (part of tier 2: where liquids come from).

Order of allocation, so that a user's mapping is never moved:

1. the wash liquid goes to the platform's wash position (fed from a bottle);
2. positions the protocol names (its reservoir map, a step's ``reservoir``);
3. reagents without a position, next free position in order of first use;
4. sample-like liquids from the layout, each its own position, in the order a person
   loads them: calibrants from the highest concentration (or level 1) down, then blanks,
   samples and controls, each group in the order of its names as people count (sample 2
   before sample 10: :func:`~plateflow.model.loading_order.natural_key`), since a person
   loads a tube rack fraction 1, 2, 3 ... whatever wells the layout gives them
   (:func:`sample_order`).

Where the platform has a sample rack (tubes or a source plate), reagents take troughs and
the layout's liquids take rack wells (a trough's dead volume is millilitres, a rack well's
tens of µL), unless a liquid needs more than a rack well holds or a multichannel head
draws it (its wells line up for the head): those take troughs.  Either overflows into
the other kind when its own is full.

With ``samples="manual"`` the sample-like liquids take no position (the user pipettes
them); with ``"auto"`` they do only when every liquid fits, and otherwise go to the user
(``ctx.samples_by_hand``, with the reason in ``ctx.samples_reason``).  More liquids
than positions is a :class:`CompileError` that counts them and says how to get under
the limit.
"""

from __future__ import annotations

from plateflow.compile import channel_spacing, channels
from plateflow.compile.context import CompileContext
from plateflow.compile.source_plates import hold_source_plates
from plateflow.errors import CompileError, InputError
from plateflow.model.concentration import in_base_units
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.loading_order import natural_key
from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.model.quantities import resolve


def liquid_key(name: str) -> str:
    """Liquids are matched case- and space-insensitively ("TMB  Substrate" = "tmb substrate")."""
    return " ".join(name.lower().split())


def layout_liquids(ctx: CompileContext, wells: list[str]) -> dict[str, list[str]]:
    """Sample-like liquid -> its wells (plate order), for a from-layout dispense."""
    liquids: dict[str, list[str]] = {}
    for well in wells:
        item = ctx.layout.get(well)
        if item is None or item.role is WellRole.EMPTY:
            raise ctx.fail(
                f"well {well} has no blank, calibrant, sample or control role in the layout, "
                "so there is no liquid to put there: give it a role or leave it out of the step"
            )
        liquids.setdefault(item.liquid(), []).append(well)
    return liquids


_GROUP = {WellRole.CALIBRANT: 0, WellRole.BLANK: 1, WellRole.SAMPLE: 2, WellRole.CONTROL: 3}


Rank = tuple[int, float, float, tuple[tuple[int, float, str], ...]]


def loading_rank(item: WellAssignment) -> Rank:
    """Where a well's liquid comes in the order a person loads them (see the module doc).

    Calibrants come highest first, by concentration when the layout gives one, else by
    level (level 1 is the highest); the other groups by name, numbers as numbers.
    Sorts on it are stable, so ties keep plate order.
    """
    name = natural_key(item.liquid())
    if item.role is WellRole.CALIBRANT:
        concentration, level = item.concentration, item.level
        if concentration is not None:  # pg/mL and ng/mL calibrants on one scale
            concentration = in_base_units(concentration, item.unit)
        return (0, -concentration if concentration is not None else 0.0,
                float(level) if level is not None else 0.0, name)
    return (_GROUP.get(item.role, 4), 0.0, 0.0, name)


def loading_order(layout: PlateLayout) -> list[str]:
    """Every liquid of the layout, once, in loading order (plate order within a rank)."""
    order = layout.plate.order()
    first: dict[str, WellAssignment] = {}
    for item in sorted(layout.wells, key=lambda w: order.get(w.well, len(order))):
        if item.role is not WellRole.EMPTY:
            first.setdefault(item.liquid(), item)
    return [name for name, _ in sorted(first.items(), key=lambda pair: loading_rank(pair[1]))]


def sample_order(ctx: CompileContext, liquids: dict[str, list[str]]) -> list[str]:
    """The layout liquids of one step in loading order (:func:`loading_rank`)."""
    def rank(item: tuple[str, list[str]]) -> Rank:
        first = ctx.layout.get(item[1][0])
        assert first is not None  # layout_liquids only returns wells with a role
        return loading_rank(first)

    return [name for name, _ in sorted(liquids.items(), key=rank)]


def allocate(ctx: CompileContext) -> None:
    """Fill ``ctx.positions`` and ``ctx.reservoirs`` for every liquid the protocol draws."""
    grid = ctx.platform.reservoir
    total = grid.positions
    wash_position = grid.wash_position
    steps = ctx.protocol.instrument
    washes = [s for s in steps if isinstance(s, WashStep)]

    def place(name: str, position: int, step: int | None) -> None:
        key = liquid_key(name)
        held = ctx.reservoirs.get(position)
        if held is not None and liquid_key(held) != key:
            where = f"step {step + 1}: " if step is not None else ""
            raise CompileError(
                f"{where}reservoir {position} cannot hold both {held!r} and {name!r}: "
                "give one of them another position", step=step)
        ctx.reservoirs[position] = held or name
        ctx.positions.setdefault(key, position)

    if washes:
        place(washes[0].reagent, wash_position, None)
    wash_key = liquid_key(washes[0].reagent) if washes else None

    # A default map (the parser's order) leaves room beside a large reagent for its
    # extra channels, so they stand side by side (compile/channel_spacing.py).
    remap = channel_spacing.spaced(ctx)
    for item in ctx.protocol.reservoirs:
        if liquid_key(item.reagent) == wash_key or (washes and item.role == "wash"):
            continue  # the wash liquid is always at the platform's wash position
        item = item.model_copy(update={"reservoir": remap.get(item.reservoir, item.reservoir)})
        if not 1 <= item.reservoir <= total:
            raise CompileError(
                f"the reservoir map puts {item.reagent!r} at position {item.reservoir}, but "
                f"platform {ctx.platform.id} has positions 1 to {total}")
        if washes and item.reservoir == wash_position:
            raise CompileError(
                f"the reservoir map puts {item.reagent!r} at position {wash_position}, which is "
                f"the wash position of platform {ctx.platform.id}: move it to another position")
        if liquid_key(item.reagent) not in ctx.positions:
            place(item.reagent, item.reservoir, None)

    for index, step in enumerate(steps):
        if isinstance(step, DispenseStep) and not step.from_layout and step.reservoir:
            step = step.model_copy(update={"reservoir": remap.get(step.reservoir,
                                                                  step.reservoir)})
            if liquid_key(step.reagent) in ctx.positions:
                if ctx.positions[liquid_key(step.reagent)] != step.reservoir:
                    raise CompileError(
                        f"step {index + 1} (dispense): {step.reagent!r} is drawn from reservoir "
                        f"{step.reservoir}, but it is already at position "
                        f"{ctx.positions[liquid_key(step.reagent)]}: use one position",
                        step=index)
                continue
            if not 1 <= step.reservoir <= total:
                raise CompileError(
                    f"step {index + 1} (dispense): reservoir {step.reservoir} does not exist "
                    f"(platform {ctx.platform.id} has positions 1 to {total})", step=index)
            if washes and step.reservoir == wash_position:
                raise CompileError(
                    f"step {index + 1} (dispense): reservoir {wash_position} is the wash "
                    f"position; draw {step.reagent!r} from another position", step=index)
            place(step.reagent, step.reservoir, index)

    # A transfer well to well from another plate holds that plate's wells first, each the
    # twin of its plate well, so that no layout liquid takes one of them.
    held = hold_source_plates(ctx, _liquids_of)
    wanted: list[tuple[str, int, bool]] = []  # (liquid, step, sample-like)
    for index, step in enumerate(steps):
        reagent_step = isinstance(step, DispenseStep) and not step.from_layout
        if isinstance(step, WashStep) or (reagent_step and index not in held):
            wanted.append((step.reagent, index, False))
    trough_only: set[str] = set()  # layout liquids a rack well cannot serve
    needs: dict[str, float] = {}    # µL each layout liquid gives to wells
    for index, step in enumerate(steps):
        if isinstance(step, DispenseStep) and step.from_layout and index not in held:
            ctx.step = index
            liquids = layout_liquids(ctx, ctx.select(step.target))
            for liquid in sample_order(ctx, liquids):
                wanted.append((liquid, index, True))
            if grid.samples is not None and ctx.samples != "manual":  # (by hand: no places)
                _rack_needs(ctx, step, liquids, needs, trough_only)

    order: dict[str, tuple[str, int, bool]] = {}  # key -> (spelling, first step, sample-like)
    for name, index, sample_like in wanted:
        key = liquid_key(name)
        if key not in ctx.positions and key not in order:
            order[key] = (name, index, sample_like)
    free = [p for p in range(1, total + 1)
            if p not in ctx.reservoirs and not (washes and p == wash_position)]
    reagents = {k: v for k, v in order.items() if not v[2]}
    layout_count = len(order) - len(reagents)
    if layout_count and (ctx.samples == "manual"
                         or (ctx.samples == "auto" and len(order) > len(free)
                             and len(reagents) <= len(free))):
        ctx.samples_by_hand = True
        ctx.samples_reason = (
            "samples='manual'" if ctx.samples == "manual" else
            f"the run would need {len(ctx.reservoirs) + len(order)} reservoir positions, "
            f"{layout_count} of them for layout liquids, and platform {ctx.platform.id} has "
            f"{total}")
        order = reagents
    if len(order) > len(free):
        pending = list(order.values())
        samples = sum(1 for _, _, sample_like in pending if sample_like)
        needed = len(ctx.reservoirs) + len(pending)
        hint = ("pool replicate samples, use fewer calibrant levels, or let the user pipette "
                "them (compile with samples 'manual' or 'auto')") if samples else \
            "combine reagents or split the run"
        raise CompileError(
            f"the run needs {needed} reservoir positions ({samples} of them for layout "
            f"liquids) but platform {ctx.platform.id} has {total}: {hint}",
            step=pending[len(free)][1])
    troughs = [p for p in free if not grid.is_sample_well(p)]
    rack = [p for p in free if grid.is_sample_well(p)]
    room = grid.samples.capacity_ul - grid.samples.dead_volume_ul if grid.samples else 0.0

    def in_rack(key: str, sample_like: bool) -> bool:
        return sample_like and key not in trough_only and needs.get(key, 0.0) <= room

    # A reagent larger than one channel takes more (compile/channels.py), from the troughs
    # every other liquid leaves: a second channel spares a refill inside its addition.
    spare = channels.budget(ctx, free, [(like, like and not in_rack(key, like) and
                                          grid.samples is not None)
                                         for key, (_, _, like) in order.items()])
    wanted = channels.demands(ctx) if troughs else {}  # (held side by side without budget)
    for position, name in list(ctx.reservoirs.items()):  # the ones the protocol placed
        spare -= channels.reserve(ctx, position, name, troughs, spare, wanted)
    for key, (name, _, sample_like) in order.items():
        first, second = (rack, troughs) if in_rack(key, sample_like) else (troughs, rack)
        position = (first or second).pop(0)
        ctx.reservoirs[position] = name
        ctx.positions[key] = position
        if not sample_like:
            spare -= channels.reserve(ctx, position, name, troughs, spare, wanted)


def _liquids_of(ctx: CompileContext, step: DispenseStep, wells: list[str]
                ) -> dict[str, list[str]]:
    """Liquid -> wells of a dispense: each well's layout liquid, or its one reagent."""
    return layout_liquids(ctx, wells) if step.from_layout else {step.reagent: wells}


def _rack_needs(ctx: CompileContext, step: DispenseStep, liquids: dict[str, list[str]],
                needs: dict[str, float], trough_only: set[str]) -> None:
    """Add what one from-layout dispense draws of each liquid to ``needs``; a liquid whose
    wells a multichannel head takes together goes to ``trough_only``."""
    # Imported here: liquid.py builds on this module.  The blocks planned here are the
    # ones the dispense then uses (ctx.blocks caches them), so this costs nothing extra.
    from plateflow.compile.liquid import head_blocks

    try:
        volume = resolve(step.volume_ul) or 0.0
    except InputError:
        volume = 0.0  # the dispense itself refuses it, with its step
    for liquid, wells in liquids.items():
        key = liquid_key(liquid)
        needs[key] = needs.get(key, 0.0) + volume * len(wells)
        try:
            blocks = head_blocks(ctx, wells, volume or None)
        except CompileError:
            continue  # the dispense says what is wrong, naming its step
        if any(head.channels > 1 for head, _ in blocks):
            trough_only.add(key)
