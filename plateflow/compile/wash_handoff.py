"""A wash's last emptying handed over to the addition after it, chunk by chunk.

Washed wells must not dry before the next reagent (kit inserts say so).  A wash empties
a column in seconds, but an addition that goes well by well (standards and samples from
their tubes, one tip each) takes minutes for a column: emptying every well first would
leave the last-filled wells dry for the whole addition.  So when a hygienic wash is
followed by such an addition, the wash's last cycle empties one head group (a column)
and the addition fills that group's wells at once, then the next group; the wells the
wash does not reach are added after.  The emptying set is parked between groups (it
touches wells and the waste, never a source); each added liquid keeps its own clean
tips, dispensing from above (:func:`plateflow.compile.removal.add_chunk`, the same
alternation as a removal over cells).

Only additions that gain are handed over: one with a well-by-well part, every part
with tips that may be parked (a partial nozzle layout cannot park, so a column-wise
addition with partial pickups stays after the wash: it is quick anyway), no mixing
(fresh tips per group) and not pipetted by hand.  It is planned on the robots whose
multi-channel pipette may take partial columns (the export robots, :func:`_robot`).
"""

from __future__ import annotations

from plateflow.compile import rules, tips
from plateflow.compile.care import load_before
from plateflow.compile.context import CompileContext
from plateflow.compile.liquid import empty_group, head_blocks
from plateflow.compile.removal import add_chunk, addition_plan
from plateflow.compile.reservoirs import layout_liquids, liquid_key
from plateflow.compile.wash import wash
from plateflow.errors import PlateflowError
from plateflow.model.platform import Head
from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.model.quantities import resolve

SOURCE = "wells kept wet"
"""``Assumption.source`` of the line that says a wash's last emptying and an addition
alternate."""


def _addition(ctx: CompileContext, index: int) -> DispenseStep | None:
    steps = ctx.protocol.instrument
    if index + 1 >= len(steps) or ctx.wash_policy == "seed" or not _robot(ctx):
        return None
    washing, addition = steps[index], steps[index + 1]
    if not isinstance(washing, WashStep) or not isinstance(addition, DispenseStep):
        return None
    if (addition.from_layout and ctx.samples_by_hand) or addition.mix_cycles:
        return None
    if resolve(addition.volume_ul) is None or ctx.tip_policy == "per-well":
        return None
    return addition


def _robot(ctx: CompileContext) -> bool:
    """The robots with an 8-channel pipette that may take partial columns (the export
    robots); the reference robot's sequences stay as its figures and tests have them."""
    wide = ctx.platform.handlers.liquid_handler.widest_head()
    return wide.partial_min is not None


def hands_over(ctx: CompileContext, index: int) -> bool:
    """Whether wash ``index`` hands its last emptying to the addition after it (module doc).

    Looks only: the addition's grouping is planned as it would be, nothing is emitted.
    """
    addition = _addition(ctx, index)
    if addition is None:
        return False
    washing = ctx.protocol.instrument[index]
    volume = resolve(addition.volume_ul)
    ctx.step = index + 1
    try:
        targets = ctx.select(addition.target)
        liquids = layout_liquids(ctx, targets) if addition.from_layout else {
            addition.reagent: targets}
        heads = [head for wells in liquids.values()
                 for head, _ in head_blocks(ctx, wells, volume)]
        ctx.step = index
        washed = set(ctx.select(washing.target))
    except PlateflowError:
        return False  # the steps' own rules say what is wrong
    finally:
        ctx.step = index
    if not washed & set(targets):
        return False
    return (any(h.channels == 1 for h in heads)
            and all(h.partial_of is None for h in heads))


def hand_over(ctx: CompileContext, index: int) -> None:
    """Compile wash ``index`` and the addition after it, alternating (module doc)."""
    addition = _addition(ctx, index)
    assert addition is not None
    volume, targets, liquids = addition_plan(ctx, addition, index + 1,
                                             "Add 100 µL of sample to each well")
    ctx.step = index
    load_before(ctx, addition, for_step=index + 1)
    added: set[str] = set()

    def last_emptying(blocks: list[tuple[Head, list[list[str]]]]) -> None:
        wanted = set(targets)
        for head, groups in blocks:
            for group in groups:
                ctx.step = index
                tips.use_set(ctx, head, "empty", "")
                empty_group(ctx, group, ctx.volume(group[0]), rules.WASH)
                chunk = wanted & set(group)
                if chunk:
                    ctx.step = index + 1
                    add_chunk(ctx, addition, liquids, chunk, volume)
                    added.update(chunk)
        ctx.step = index

    washing = ctx.protocol.instrument[index]
    assert isinstance(washing, WashStep)
    wash(ctx, washing, handoff=last_emptying)
    ctx.step = index + 1
    rest = [w for w in targets if w not in added]  # wells the wash did not reach
    if rest:
        add_chunk(ctx, addition, liquids, set(rest), volume)
    # the wash's sets stay parked for the next wash; the addition's tips are done
    tips.keep_sets(ctx, {"empty", f"fill {liquid_key(washing.reagent)}"})
    ctx.step = index
    ctx.assume("order", "handed over", "",
               f"the wash's last emptying and step {index + 2}'s addition alternate column "
               "by column (each emptied column filled again at once), so that no washed well "
               "stands dry while the addition goes well by well", source=SOURCE)
