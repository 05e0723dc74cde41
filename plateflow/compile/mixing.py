"""Rule 2.1 (dispense), its mixing part: pipette-mix the wells just filled, same tips.

A dispense with ``mix_cycles`` aspirates and dispenses in each group of wells right
after filling it, with the tips that dispensed; those tips then carry the wells'
contents, so they are marked dirty and the next group starts with fresh tips (a tip that
mixed never goes back into the reservoir).
"""

from __future__ import annotations

from plateflow.compile import rules, tips
from plateflow.compile.context import EPSILON, CompileContext
from plateflow.model.commands import Mix
from plateflow.model.handling import mix_fraction
from plateflow.model.platform import Head
from plateflow.model.quantities import Amount, resolve


def mix_group(ctx: CompileContext, head: Head, group: list[str], cycles: int,
              stated: Amount | None = None) -> None:
    """Mix ``cycles`` times in ``group`` with the tips on ``head``: ``stated``, the text's
    mixing volume ("mix 5 times with 40 µL"), at most what the wells hold; else the table's
    ``mix_fraction`` of what they hold (model/handling.py)."""
    if cycles <= 0:  # most dispenses mix nowhere: no volume to work out per group
        return
    held = min(ctx.volume(w) for w in group)
    if stated is not None and resolve(stated):
        held = min(held, float(resolve(stated)))
    else:  # part of what the wells hold: drawing all of it pulls air and foams
        held *= mix_fraction()
    volume = min(held, ctx.capacity(head))
    if volume <= EPSILON:
        return
    ctx.emit(Mix, rules.DISPENSE, location=ctx.plate(group), volume_ul=volume,
             cycles=cycles)
    tips.dirty(ctx, head)


def fresh_tips(ctx: CompileContext, head: Head, liquid: str) -> None:
    """Replace tips that mixed in wells before they draw from the reservoir again."""
    held = ctx.held.get(head.name)
    if held is not None and not held.clean:
        tips.eject(ctx, head)
        tips.install(ctx, head, liquid)
