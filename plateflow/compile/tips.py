"""Tier 3 of the compiler: head selection and the tip policy (rules 3.1, 3.2).

Policies (``tip_policy``):

* ``per-liquid`` (default, the paper's Fig. 5): one INSTALL per head per liquid per
  step; the tips serve every group of that liquid in the step, then EJECT.
* ``per-well``: fresh tips for every group (every well, for the 1-channel head).
* ``reuse``: like ``per-liquid``, but tips stay on across steps for the same liquid as
  long as they only ever dispensed into empty wells; they are ejected as soon as a
  different liquid needs the head, or at the end of the run.

A different liquid always takes fresh tips, whatever the policy.
"""

from __future__ import annotations

from plateflow.compile import drops, rules
from plateflow.compile.context import CompileContext, HeldTips
from plateflow.model.commands import Eject, Install, Select1Channel, Select4Channel, SelectChannels
from plateflow.model.platform import Head

_SELECT = {"SELECT_4_CHANNEL": Select4Channel, "SELECT_1_CHANNEL": Select1Channel}


def _activate(ctx: CompileContext, head: Head) -> None:
    command = _SELECT.get(head.select)
    if command is not None:
        ctx.emit(command, rules.WELL_GROUPING)
    else:
        ctx.emit(SelectChannels, rules.WELL_GROUPING, channels=head.channels)
    ctx.active_head = head.name


def select_head(ctx: CompileContext, head: Head) -> None:
    """Activate ``head`` unless it is already the active one.

    A partial configuration of a head (``Head.partial``) shares the mount's nozzles: tips
    another configuration of that mount holds are dropped (a wash's tip set parked)
    first, since a nozzle layout changes only without tips on.
    """
    if ctx.active_head == head.name:
        return
    for name, held in list(ctx.held.items()):
        if name == head.name:
            continue
        other = ctx.head(name)
        if other.physical != head.physical:
            continue
        _activate(ctx, other)
        if held.role and other.partial_of is None:
            ctx.emit(Eject, rules.TIP_EJECT, park=True)
            ctx.parked[(name, held.role)] = held.tips
        else:
            ctx.emit(Eject, rules.TIP_EJECT)
        ctx.held.pop(name)
    _activate(ctx, head)


_THRIFTIER = {"per-well": ("per-liquid", "reuse"), "per-liquid": ("reuse",), "reuse": ()}
"""Tip policies that take fewer tips than each (never the one in use: review22 F9)."""


def _out_of_tips(ctx: CompileContext) -> Exception:
    total = ctx.platform.tips.total
    if any(a.step <= ctx.step and a.parameter == drops.NOTE and a.value == "contact"
           for a in ctx.assumptions):  # compile/drops.py: no policy shares those tips
        # (an earlier step's contact dispenses may have taken the tips this step lacks)
        return ctx.fail(
            f"the run needs more than the {total} tips platform {ctx.platform.id} holds "
            "(reached at this step): its volume is a drop that stays on the tip dispensed "
            "from the top of a well, so each group of wells takes fresh tips that dispense "
            "in contact with what the wells hold; use a platform that touches tips off on "
            "the wall (an Opentrons export), add this liquid by hand, or split the run")
    other = _THRIFTIER.get(ctx.tip_policy, ())
    fixes = [f"use tip policy {' or '.join(repr(p) for p in other)}"] if other else []
    if not ctx.samples_by_hand:
        fixes.append("give the standards and samples by hand (--samples manual: each "
                     "liquid of the layout otherwise takes a tip of its own)")
    fixes.append("split the run")
    return ctx.fail(
        f"the run needs more than the {total} tips platform {ctx.platform.id} holds "
        f"(reached at this step with tip policy {ctx.tip_policy!r}): "
        + ", ".join(fixes[:-1]) + (", or " if len(fixes) > 1 else "") + fixes[-1])


def _partial_tips(ctx: CompileContext, nozzles: int) -> list[int]:
    """Tips for a partial pickup: from the back of a rack column (row A) forward, in columns
    taken from the end of the racks, so that a full-column pickup never lands on a column
    partial pickups have started.  Opentrons' H1 nozzle leads: the idle nozzles hang over
    the rows behind the tips taken, which must hold no tip (Opentrons' own tip order)."""
    rows = ctx.platform.tips.rows
    if len(ctx.partial_rows) < nozzles:
        end = ctx.partial_end if ctx.partial_end is not None else ctx.platform.tips.total
        start = end - rows
        if start < ctx.next_tip:
            raise _out_of_tips(ctx)
        ctx.partial_end = start
        ctx.partial_rows = list(range(start, end))
    tips = ctx.partial_rows[:nozzles]
    del ctx.partial_rows[:nozzles]
    return tips


def install(ctx: CompileContext, head: Head, liquid: str) -> None:
    """Pick up one fresh tip per channel of the (active) ``head``."""
    if head.partial_of is not None:
        tips = _partial_tips(ctx, head.channels)
    else:
        end = ctx.partial_end if ctx.partial_end is not None else ctx.platform.tips.total
        if ctx.next_tip + head.channels > end:
            raise _out_of_tips(ctx)
        tips = list(range(ctx.next_tip, ctx.next_tip + head.channels))
        ctx.next_tip += head.channels
    ctx.emit(Install, rules.TIP_INSTALL, tips=tips)
    ctx.held[head.name] = HeldTips(liquid=liquid, tips=tips)


def eject(ctx: CompileContext, head: Head) -> None:
    """Drop ``head``'s tips into the tip waste (selecting it first if needed)."""
    select_head(ctx, head)
    ctx.emit(Eject, rules.TIP_EJECT)
    ctx.held.pop(head.name, None)


def begin_block(ctx: CompileContext, head: Head, liquid: str) -> None:
    """Get ``head`` ready to pipette ``liquid``: selected, with suitable tips on."""
    select_head(ctx, head)
    held = ctx.held.get(head.name)
    if held is not None:
        if ctx.tip_policy == "reuse" and held.clean and held.liquid == liquid:
            return
        eject(ctx, head)
    install(ctx, head, liquid)


def between_groups(ctx: CompileContext, head: Head, liquid: str) -> None:
    """Under ``per-well``, a group after the first of a block takes fresh tips."""
    if ctx.tip_policy == "per-well":
        eject(ctx, head)
        install(ctx, head, liquid)


def end_block(ctx: CompileContext, head: Head) -> None:
    """Eject after a block, unless ``reuse`` may keep the (clean) tips for later."""
    held = ctx.held.get(head.name)
    if held is None:
        return
    if ctx.tip_policy == "reuse" and held.clean:
        return
    eject(ctx, head)


def dirty(ctx: CompileContext, head: Head) -> None:
    """The tips on ``head`` touched liquid in a well: they may not be reused later."""
    held = ctx.held.get(head.name)
    if held is not None:
        held.clean = False


def use_set(ctx: CompileContext, head: Head, role: str, liquid: str) -> None:
    """Put the wash tip set ``role`` ("fill" or "empty") on ``head``.

    Another set on the head is parked in its rack spots; the wanted set is picked up
    again where it was parked, or taken fresh.  A partial nozzle layout cannot put tips
    back into a rack (Opentrons refuses it), so there each set is dropped and taken
    fresh.  Fill tips only ever touch the wash liquid (they dispense from above),
    emptying tips only wells and the waste, so neither carries one into the other.
    """
    select_head(ctx, head)
    held = ctx.held.get(head.name)
    if held is not None:
        if held.role == role:
            return
        if held.role and head.partial_of is None:
            ctx.emit(Eject, rules.TIP_EJECT, park=True)
            ctx.parked[(head.name, held.role)] = held.tips
            ctx.held.pop(head.name)
        else:
            eject(ctx, head)
    parked = ctx.parked.pop((head.name, role), None)
    if parked is None:
        install(ctx, head, liquid)
        ctx.held[head.name].role = role
        return
    ctx.emit(Install, rules.TIP_INSTALL, tips=parked)
    ctx.held[head.name] = HeldTips(liquid=liquid, clean=role.startswith("fill"), tips=parked,
                                   role=role)


def end_sets(ctx: CompileContext) -> None:
    """After a wash: drop the sets still on a head; parked ones stay (used) in the rack."""
    for name, held in list(ctx.held.items()):
        if held.role:
            eject(ctx, ctx.head(name))
    ctx.parked.clear()


def keep_sets(ctx: CompileContext, roles: set[str] | None = None) -> None:
    """After a hygienic wash: its sets go back to their rack spots for the next wash.

    A fill set (its role names the wash liquid) has touched only that liquid, an emptying
    set only wells and the waste and never a source, so the next wash with that liquid
    takes them again (two tip sets per head for the run's washes, not per wash).  A
    partial nozzle layout cannot park tips: its set is dropped, and so is a set whose
    role is not in ``roles`` (when given: an addition's tips after a handed-over wash).
    """
    for name, held in list(ctx.held.items()):
        if not held.role:
            continue
        head = ctx.head(name)
        if head.partial_of is not None or (roles is not None and held.role not in roles):
            eject(ctx, head)
            continue
        select_head(ctx, head)
        ctx.emit(Eject, rules.TIP_EJECT, park=True)
        ctx.parked[(name, held.role)] = held.tips
        ctx.held.pop(name)


def flush(ctx: CompileContext) -> None:
    """Eject whatever tips are still on a head at the end of the run."""
    for name in list(ctx.held):
        eject(ctx, ctx.head(name))
