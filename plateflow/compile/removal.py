"""Tier 2 of the compiler: the removal (rule 2.2), and cells that never stand dry.

A removal takes what the wells hold (or the stated volume) into the solution waste.

Wells that hold cells on their bottom (``CompileContext.over_cells``: a seeded plate
start, a layout start with cells) must not stand empty: a monolayer dries within
minutes.  When such a removal empties wells and the very next step adds to them (fresh
medium, compound, MTT reagent, a fixative), the two steps are interleaved
(:func:`interleaves`, :func:`interleave`): the wells are taken chunk by chunk (a column
for a multichannel head, a head block of the reference robot's 4-channel head, single
wells), and each chunk is emptied and at once filled again before the next chunk is
emptied.  The emptying has its own tips (they touch wells and the waste, never a source)
and each added liquid has its own clean tips (dispensed from above, so they may go back to
it; a compound per plate map keeps its own, as in a plain dispense); the sets are parked
in their rack spots between chunks, as a wash's are.  The text may
say to empty every well first; the cells still come first, and an assumption line says
so.  A wash between the two steps is not interleaved: the wash is a plate operation of its
own (:mod:`plateflow.compile.wash`).
"""

from __future__ import annotations

from plateflow.compile import rules, start, tips
from plateflow.compile.care import load_before
from plateflow.compile.context import EPSILON, CompileContext
from plateflow.compile.liquid import (
    blocks_by_volume,
    check_fill,
    draw_from,
    empty_group,
    head_blocks,
    required_volume,
    trips,
)
from plateflow.compile.mixing import mix_group
from plateflow.compile.reservoirs import layout_liquids, liquid_key
from plateflow.compile.transport import ready_to_pipette
from plateflow.model.commands import Dispense
from plateflow.model.platform import Head
from plateflow.model.protocol import DispenseStep, RemoveStep
from plateflow.model.quantities import resolve

SOURCE = "cells kept wet"
"""``Assumption.source`` of the line that says a removal and an addition alternate."""


def removal_takes(ctx: CompileContext, step: RemoveStep) -> dict[str, float]:
    """Well -> µL the removal takes out (plate order); wells with nothing to take are left out.

    A well the run has not filled yet holds what the user put there by hand; the step
    must then say how much (that volume is recorded in ``preloaded``).
    """
    stated = resolve(step.volume_ul)
    if stated is not None and stated <= 0:
        raise ctx.fail(f"the remove volume is {stated:g} µL: it must be more than 0")
    takes: dict[str, float] = {}
    for well in ctx.select(step.target):
        held = ctx.volume(well)
        if held <= EPSILON and well not in ctx.touched:
            if start.declared(ctx):
                raise ctx.fail(
                    f"well {well} holds no liquid at the start (the plate start puts none "
                    "there) and nothing this run put there: remove only from the wells that "
                    "hold liquid, or add this well to the plate start (the text or the "
                    "layout's start column)")
            if stated is None:
                raise ctx.fail(
                    f"well {well} holds nothing this run put there and the step gives no "
                    "volume: state how much to remove (e.g. 100 µL) or drop the step")
            if stated > ctx.well_capacity + EPSILON:
                raise ctx.fail(f"well {well} cannot hold the {stated:g} µL to remove "
                               f"({ctx.well_capacity:g} µL wells)")
            ctx.preloaded[well] = stated
            ctx.volumes[well] = stated
            held = stated
        take = held if stated is None else min(stated, held)
        if take > EPSILON:
            takes[well] = take
    return takes


def remove(ctx: CompileContext, step: RemoveStep) -> None:
    """Rule 2.2: empty the wells (or take the stated volume) into the solution waste."""
    takes = removal_takes(ctx, step)
    if not takes:
        return
    ready_to_pipette(ctx)
    for head, groups in blocks_by_volume(ctx, list(takes), takes):
        tips.begin_block(ctx, head, "")
        for index, group in enumerate(groups):
            if index:
                tips.between_groups(ctx, head, "")
            tips.dirty(ctx, head)
            empty_group(ctx, group, takes[group[0]], rules.REMOVE)
        tips.end_block(ctx, head)


def interleaves(ctx: CompileContext, index: int) -> bool:
    """Whether step ``index`` (a removal) and the addition after it alternate chunk by chunk.

    So they do when the removal empties wells that hold cells and the next step dispenses
    into some of them by robot (not a from-layout addition the user pipettes by hand).
    Looks only, emits nothing.
    """
    steps = ctx.protocol.instrument
    if index + 1 >= len(steps) or not ctx.over_cells:
        return False
    removal, addition = steps[index], steps[index + 1]
    if not isinstance(removal, RemoveStep) or not isinstance(addition, DispenseStep):
        return False
    if addition.from_layout and ctx.samples_by_hand:
        return False
    if resolve(addition.volume_ul) is None:
        return False  # the addition's own rule says what is missing
    emptied = _emptied_cells(ctx, removal)
    if not emptied:
        return False
    ctx.step = index + 1
    try:
        return bool(emptied & set(ctx.select(addition.target)))
    finally:
        ctx.step = index


def _emptied_cells(ctx: CompileContext, removal: RemoveStep) -> set[str]:
    """Wells over cells that the removal would leave empty (it takes all they hold)."""
    stated = resolve(removal.volume_ul)
    wells = set(ctx.select(removal.target)) & ctx.over_cells
    return {w for w in wells if ctx.volume(w) > EPSILON
            and (stated is None or stated + EPSILON >= ctx.volume(w))}


def interleave(ctx: CompileContext, index: int) -> None:
    """Steps ``index`` (removal) and ``index + 1`` (addition) chunk by chunk (module doc).

    Each command keeps its own step (``ctx.step``), so the listing, the rule table and the
    scripts still name the step that asked for it.
    """
    removal = ctx.protocol.instrument[index]
    addition = ctx.protocol.instrument[index + 1]
    assert isinstance(removal, RemoveStep) and isinstance(addition, DispenseStep)
    ctx.step = index
    takes = removal_takes(ctx, removal)
    volume, targets, liquids = addition_plan(ctx, addition, index + 1,
                                             "Add 100 µL of medium to each well")
    ctx.step = index
    ready_to_pipette(ctx)
    load_before(ctx, addition, for_step=index + 1)  # a cold reagent: loaded before the pair
    chunks = _chunks(ctx, list(takes))
    _note(ctx, index, chunks)
    added: set[str] = set()
    for chunk in chunks:
        ctx.step = index
        for head, groups in blocks_by_volume(ctx, chunk, takes):
            tips.use_set(ctx, head, "empty", "")
            for group in groups:
                empty_group(ctx, group, takes[group[0]], rules.REMOVE)
        ctx.step = index + 1
        add_chunk(ctx, addition, liquids, set(chunk), volume)
        added.update(chunk)
    rest = [w for w in targets if w not in added]  # wells the removal did not touch
    if rest:
        add_chunk(ctx, addition, liquids, set(rest), volume)
    tips.end_sets(ctx)


def addition_plan(ctx: CompileContext, addition: DispenseStep, index: int, example: str
                  ) -> tuple[float, list[str], dict[str, list[str]]]:
    """The volume, wells and per-liquid wells of addition ``index`` that another step's
    emptying alternates with (a removal over cells, a wash handed over); ``ctx.step`` is
    left at ``index``, so that its errors name the addition."""
    ctx.step = index
    volume = required_volume(ctx, addition.volume_ul, "dispense volume", example)
    targets = ctx.select(addition.target)
    liquids = layout_liquids(ctx, targets) if addition.from_layout else {
        addition.reagent: targets}
    return volume, targets, liquids


def _chunks(ctx: CompileContext, wells: list[str]) -> list[list[str]]:
    """The wells in the widest head's groups (a column, a head block), then singles."""
    return [group for _, groups in head_blocks(ctx, wells) for group in groups]


def add_chunk(ctx: CompileContext, step: DispenseStep, liquids: dict[str, list[str]],
         wells: set[str], volume: float) -> None:
    """The addition of ``step`` into ``wells`` (the chunk just emptied), liquid by liquid.

    Each liquid has its own clean tip set per head, parked between chunks: it dispenses
    from above the film the emptying left, so it touches only its own liquid and may go
    back to it (a compound per plate map keeps its own tips as a plain dispense does).  A
    mix after the dispense, or the per-well tip policy, takes fresh tips per group instead.
    """
    parked = not step.mix_cycles and ctx.tip_policy != "per-well"
    for liquid, members in liquids.items():
        wanted = [w for w in members if w in wells]
        if not wanted:
            continue
        check_fill(ctx, wanted, volume)
        position = ctx.positions[liquid_key(liquid)]
        for head, groups in head_blocks(ctx, wanted, volume):
            for group in groups:
                if parked:
                    tips.use_set(ctx, head, f"fill {liquid_key(liquid)}", liquid)
                else:
                    _fresh(ctx, head, liquid)
                _dispense_group(ctx, head, group, liquid, position, volume)
                mix_group(ctx, head, group, step.mix_cycles, step.mix_volume_ul)
            if not parked:
                tips.eject(ctx, head)


def _fresh(ctx: CompileContext, head: Head, liquid: str) -> None:
    """Fresh tips for ``liquid`` on ``head``: a parked set is parked, others dropped."""
    held = ctx.held.get(head.name)
    if held is not None and (not held.role or held.role == "add"):
        tips.eject(ctx, head)  # tips that mixed in wells: dropped
    tips.use_set(ctx, head, "add", liquid)  # parks an emptying or fill set


def _dispense_group(ctx: CompileContext, head: Head, group: list[str], liquid: str,
                    position: int, volume: float) -> None:
    plate = ctx.plate(group)
    for part in trips(volume, ctx.capacity(head)):
        draw_from(ctx, position, liquid, part, len(group), rules.DISPENSE)
        # From above: into the film of medium over the cells, never onto them.
        ctx.emit(Dispense, rules.DISPENSE, dest=plate, volume_ul=part, above=True)
    for well in group:
        ctx.add(well, volume)


def _note(ctx: CompileContext, index: int, chunks: list[list[str]]) -> None:
    """The assumption line: the text's order changed so that the cells never dry."""
    widest = max(len(c) for c in chunks)
    axis = ctx.platform.handlers.liquid_handler.widest_head().line_axis()
    how = ("well by well" if widest == 1 else "column by column" if axis == "column"
           else f"{widest} wells at a time (a head block)")
    ctx.assume(
        "order", "interleaved", "",
        f"the wells hold cells, so this removal and step {index + 2}'s addition alternate "
        f"{how}, each emptied well filled again at once, instead of emptying every well "
        "first as the text reads: a cell monolayer must not dry; the emptying tips never "
        "go back to a source", source=SOURCE)
