"""Tier 2 of the compiler: the wash (rule 2.3), a plate operation.

Two policies (``CompileContext.wash_policy``, from the platform's ``wash_policy``):

* ``hygienic`` (default): the wells are emptied first if they hold liquid; then per
  cycle every target well is filled (by whole head groups: a column for an 8-channel
  pipette, a group of 4 on the reference robot, then single wells), and then every
  well is emptied.  Filling dispenses from above the liquid, so the fill tips touch
  only the wash liquid and may go back to it; emptying has its own tips, which touch
  wells and the waste and never a source.  Both sets are parked in their rack spots
  between cycles (``EJECT(park=True)`` and ``INSTALL`` of the same tips) and kept for
  the run's next wash.  Each well stands empty for about one pass over the plate, not
  for the whole wash (short columns on an 8-channel robot: :mod:`wash_columns`; the
  last emptying handed to a well-by-well addition: :mod:`wash_handoff`).  A soak
  (``WashStep.soak_s``) is a wait with every well full, after the cycle's last fill.
* ``seed``: the paper's Fig. 5: each head block runs all its cycles, group by group,
  ``[ASPIRATE(wash) -> DISPENSE(plate) -> ASPIRATE(plate) -> DISPENSE(waste)]``, with
  one tip set per head block (a soak waits after each group's fill).  Those tips
  return to the wash liquid after the waste: the simulator lists it as a tip hygiene
  warning.

A wash that states no volume uses the platform's default (an assumption).
"""

from __future__ import annotations

from collections.abc import Callable

from plateflow.compile import rules, tips
from plateflow.compile.context import EPSILON, CompileContext
from plateflow.compile.drops import placement
from plateflow.compile.liquid import (
    blocks_by_volume,
    draw_from,
    empty_group,
    head_blocks,
    to_waste,
    trips,
)
from plateflow.compile.reservoirs import liquid_key
from plateflow.compile.transport import ready_to_pipette
from plateflow.compile.wash_columns import WASH_WELLS, emptying_blocks, free_companions
from plateflow.model.commands import Aspirate, Dispense, Wait
from plateflow.model.platform import Head
from plateflow.model.protocol import WashStep
from plateflow.model.quantities import resolve


def wash_volume(ctx: CompileContext, step: WashStep) -> float:
    """The wash volume per well: as stated, else the platform's default for this plate."""
    volume = resolve(step.volume_ul)
    if volume is not None:
        if volume <= 0:
            raise ctx.fail(f"the wash volume is {volume:g} µL: it must be more than 0")
        return volume
    volume = ctx.platform.defaults.wash_volume(ctx.plate_size)
    if volume is None:
        raise ctx.fail(
            f"no wash volume is given and platform {ctx.platform.id} has no default for "
            f"{ctx.plate_size}-well plates: state it in the text (e.g. 'wash 3 times with "
            f"300 µL') or add defaults.wash_volume_ul.{ctx.plate_size} to the platform file")
    ctx.assume("volume_ul", volume, "µL",
               f"volume not stated, used the platform default {volume:g} µL")
    return volume


Handoff = Callable[[list[tuple[Head, list[list[str]]]]], None]
"""Empties the last cycle's head groups itself (chunk by chunk with the next addition)."""


def wash(ctx: CompileContext, step: WashStep, handoff: Handoff | None = None) -> None:
    """Rule 2.3: ``repeats`` cycles of fill from the wash position and empty to waste.

    With ``handoff`` (hygienic policy only) the last cycle's wells are left full and its
    head blocks go to ``handoff``, which empties them (:mod:`plateflow.compile.wash_handoff`).
    """
    volume = wash_volume(ctx, step)
    if volume > ctx.well_capacity + EPSILON:
        raise ctx.fail(f"{volume:g} µL of wash liquid does not fit a {ctx.plate_size}-well "
                       f"plate's {ctx.well_capacity:g} µL wells: lower the wash volume")
    wells = ctx.select(step.target)
    held = {w: ctx.volume(w) for w in wells}
    ready_to_pipette(ctx)
    if ctx.wash_policy == "seed":
        _seed(ctx, step, wells, held, volume)
    else:
        _hygienic(ctx, step, wells, held, volume, handoff)
        return
    # Each cycle fills and empties again: the wells end empty.
    for well in wells:
        ctx.volumes[well] = 0.0
        ctx.touched.add(well)


def _hygienic(ctx: CompileContext, step: WashStep, wells: list[str], held: dict[str, float],
              volume: float, handoff: Handoff | None) -> None:
    full = [w for w in wells if held[w] > EPSILON]
    if full:
        for head, groups in emptying_blocks(ctx, full, held):
            tips.use_set(ctx, head, "empty", "")
            for group in groups:
                empty_group(ctx, group, held[group[0]], rules.WASH)
    position = ctx.positions[liquid_key(step.reagent)]
    extra = free_companions(ctx, wells, volume)
    if extra:
        ctx.assume(WASH_WELLS, ", ".join(extra), "",
                   f"wells {_listed(extra)} (used by no step) are washed with their columns, "
                   "filled and emptied every cycle, so that the multi-channel pipette takes "
                   "whole columns: they end empty; do not keep them for a later run",
                   source="platform limit")
        wells.extend(extra)  # the caller's list: they end empty with the others
    blocks = head_blocks(ctx, wells, volume)
    soak = soak_seconds(ctx, step)
    fill = f"fill {liquid_key(step.reagent)}"  # a set per wash liquid, kept for the next wash
    for cycle in range(step.repeats):
        for head, groups in blocks:
            tips.use_set(ctx, head, fill, step.reagent)
            parts = trips(volume, ctx.capacity(head))
            for group in groups:
                plate = ctx.plate(group)
                for part in parts:
                    if head.name not in ctx.held:  # dropped after a contact dispense
                        tips.use_set(ctx, head, fill, step.reagent)
                    draw_from(ctx, position, step.reagent, part, len(group), rules.WASH)
                    # From above; a drop too small to fall off the tip: touched off, or
                    # in contact with the emptied well (those tips are dropped at once:
                    # they never go back to the wash liquid nor into the rack)
                    top, touch_off = placement(ctx, head, group, part, True)
                    ctx.dispense(rules.WASH, plate, part, top, touch_off)
                    if not top:
                        tips.eject(ctx, head)
                ctx.add_each(group, volume)
        _soak(ctx, soak)
        if handoff is not None and cycle == step.repeats - 1:
            handoff(blocks)  # the wells' last emptying, each chunk refilled at once
            break
        for head, groups in blocks:
            tips.use_set(ctx, head, "empty", "")
            for group in groups:
                empty_group(ctx, group, volume, rules.WASH)
    tips.keep_sets(ctx, {"empty", fill})  # a handed-over addition's tips are dropped


def _listed(wells: list[str], most: int = 8) -> str:
    shown = ", ".join(wells[:most])
    return shown + (f" and {len(wells) - most} more" if len(wells) > most else "")


def soak_seconds(ctx: CompileContext, step: WashStep) -> float:
    """The soak of each cycle (0 when the text states none)."""
    soak = resolve(step.soak_s)
    if soak is None:
        return 0.0
    if soak < 0:
        raise ctx.fail(f"the wash soak is {soak:g} s: it must be 0 or more")
    return soak


def _soak(ctx: CompileContext, seconds: float) -> None:
    """The wash liquid stands in the filled wells (after the last fill of the cycle, so
    that every well soaks at least that long) before they are emptied."""
    if seconds > 0:
        ctx.emit(Wait, rules.WASH, seconds=seconds)


def _seed(ctx: CompileContext, step: WashStep, wells: list[str], held: dict[str, float],
          volume: float) -> None:
    position = ctx.positions[liquid_key(step.reagent)]
    soak = soak_seconds(ctx, step)
    for head, groups in blocks_by_volume(ctx, wells, held):
        tips.begin_block(ctx, head, step.reagent)
        parts = trips(volume, ctx.capacity(head))
        for index, group in enumerate(groups):
            if index:
                tips.between_groups(ctx, head, step.reagent)
            tips.dirty(ctx, head)
            plate = ctx.plate(group)
            if held[group[0]] > EPSILON:
                empty_group(ctx, group, held[group[0]], rules.WASH, plate)
            channels = len(group)
            for _ in range(step.repeats):
                for part in parts:
                    draw_from(ctx, position, step.reagent, part, channels, rules.WASH)
                    ctx.emit(Dispense, rules.WASH, dest=plate, volume_ul=part)
                _soak(ctx, soak)
                for part in parts:
                    ctx.emit(Aspirate, rules.WASH, source=plate, volume_ul=part)
                    to_waste(ctx, part, channels, rules.WASH)
        tips.end_block(ctx, head)
