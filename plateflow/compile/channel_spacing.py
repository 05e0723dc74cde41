"""Room beside a large reagent for its extra channels, in the parser's reservoir map.

The parser numbers the reagents in order of first use (the wash liquid at the wash
position, then 2, 3, 4 ...): it knows no trough sizes.  A reagent that needs a second
trough (:mod:`plateflow.compile.channels`) then gets the first one free after every
other reagent, two or three troughs away from its first, with other liquids between: the
user pours one liquid into troughs apart, and a slip fills the wrong one.  When the map
is that default (it says nothing about where the user wants a liquid), the positions are
spread out before allocation so each reagent is followed by the troughs its extra
channels need; a map the text chose is kept as written.  Robots with a backend regroup
their troughs once the plan settles instead (:mod:`plateflow.export.plan_channels`),
since their troughs and tubes are only known there.
"""

from __future__ import annotations

from plateflow.compile import channels
from plateflow.compile.context import CompileContext
from plateflow.model.protocol import DispenseStep, StructuredProtocol, WashStep
from plateflow.simulate.sources import is_sample_well

WASH_POSITION = 1
"""The position the parser gives the first wash liquid (parse/reservoirs.WASH_POSITION)."""


def _key(name: str) -> str:
    return " ".join(name.lower().split())  # compile.reservoirs.liquid_key (no cycle)


def default_map(protocol: StructuredProtocol) -> bool:
    """Whether the protocol's reservoir map is the parser's default: the first wash liquid
    at the wash position, every other reagent the next position in order of first use."""
    if not protocol.reservoirs:
        return False
    washes = [_key(s.reagent) for s in protocol.instrument if isinstance(s, WashStep)]
    default = {(WASH_POSITION, washes[0])} if washes else set()
    seen = {key for _, key in default}
    after = WASH_POSITION
    for step in protocol.instrument:
        if isinstance(step, WashStep) or (isinstance(step, DispenseStep)
                                          and not step.from_layout):
            key = _key(step.reagent)
            if key not in seen:
                seen.add(key)
                after += 1
                default.add((after, key))
    return {(item.reservoir, _key(item.reagent)) for item in protocol.reservoirs} == default


def spaced(ctx: CompileContext) -> dict[int, int]:
    """Map position -> position that leaves after each reagent of a default map the
    troughs its extra channels need (empty when nothing moves, the map was chosen, the
    platform has a backend, or the troughs would run out); says so per moved reagent."""
    grid = ctx.platform.reservoir
    if ctx.platform.backend is not None or not default_map(ctx.protocol):
        return {}
    items = sorted((item for item in ctx.protocol.reservoirs
                    if item.reservoir != grid.wash_position), key=lambda i: i.reservoir)
    if not items:
        return {}
    wanted = channels.demands(ctx)
    remap: dict[int, int] = {}
    at = items[0].reservoir
    for item in items:
        demand, largest = wanted.get(_key(item.reagent), (0.0, 0.0))
        remap[item.reservoir] = at
        at += channels.channels_needed(ctx, item.reservoir, demand, largest) if demand else 1
    used = range(items[0].reservoir, at)
    if all(old == new for old, new in remap.items()) or any(
            p > grid.positions or p == grid.wash_position or is_sample_well(ctx.platform, p)
            for p in used):
        return {}
    saved = ctx.step
    for item in items:
        new = remap[item.reservoir]
        step = next((i for i, s in enumerate(ctx.protocol.instrument)
                     if _key(getattr(s, "reagent", "") or "") == _key(item.reagent)), None)
        if new == item.reservoir or step is None:
            continue
        ctx.step = step
        ctx.assume("reservoir", new, "",
                   f"{item.reagent} stands at position {new}, not {item.reservoir} as the "
                   "reagent-reservoir mapping numbers it, so that each reagent's channels "
                   "are side by side", source="platform limit")
    ctx.step = saved
    return remap
