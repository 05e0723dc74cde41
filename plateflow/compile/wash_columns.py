"""Short columns in a hygienic wash: whole head columns, with the plate's free wells.

A wash alternates two tip sets on one pipette every cycle (clean fill tips, emptying
tips), parked in their rack spots in between.  A partial nozzle layout cannot park tips
(Opentrons 8.8 refuses any drop into a tip rack while a pipette is configured for a
partial pickup: "Cannot return tip to a tiprack while the pipette is configured for
partial tip"), and fresh partial tips every cycle would cost two sets per column size
and cycle.  So a column the wash reaches in part (rows A-G of an ELISA layout that
leaves row H unused) is washed with the whole head where the wells it misses are
*free*: no layout role, no step names them, and they hold nothing.  They take the
wash liquid with their column and are emptied with it every cycle, so they end empty
(with a film of wash buffer): harmless in a well nothing uses, and said in the run's
assumptions so that nobody keeps those wells for a later run.

Before the first cycle the wells that hold liquid are emptied; the free wells hold
none, and aspirating from an empty well is refused, so that emptying takes the short
columns with a partial pickup (fresh tips, dropped after: they touched well contents).
"""

from __future__ import annotations

from plateflow.compile.context import EPSILON, CompileContext
from plateflow.compile.grouping import head_stride, plan_blocks, too_small_for
from plateflow.errors import PlatformError
from plateflow.model.commands import Assumption
from plateflow.model.layout import row_name
from plateflow.model.platform import Head

WASH_WELLS = "wash_wells"
"""``Assumption.parameter`` of the line naming the free wells a wash takes."""


def washed_free_wells(assumptions: list[Assumption]) -> list[str]:
    """One line for a script header: the free wells the run's washes take, and where."""
    lines = [a for a in assumptions if a.parameter == WASH_WELLS]
    if not lines:
        return []
    steps = ", ".join(str(a.step + 1) for a in lines)
    what = lines[0].message.split(": ", 1)[-1]
    return [f"washes (step{'s' if len(lines) > 1 else ''} {steps}): {what}"]


def _wide(ctx: CompileContext) -> tuple[Head, int] | None:
    """The multi-channel head (one that may pick up partial columns) and its well stride."""
    wide = ctx.platform.handlers.liquid_handler.widest_head()
    if wide.channels < 2 or wide.partial_min is None or wide.line_axis() != "column":
        return None
    stride = head_stride(wide, ctx.platform, ctx.plate_size)
    if stride is None or wide.channels * stride > ctx.layout.plate.rows:
        return None
    return wide, stride


def _named_by_steps(ctx: CompileContext) -> set[str]:
    """Wells some step names in a well list (outside the layout's roles)."""
    named: set[str] = set()
    for step in ctx.protocol.instrument:
        for attr in ("target", "sources", "targets"):
            value = getattr(step, attr, None)
            if isinstance(value, list):
                named.update(ctx.layout.plate.normalize(w) for w in value if isinstance(w, str))
    return named


def free_companions(ctx: CompileContext, wells: list[str], volume: float) -> list[str]:
    """Free wells that complete the wash's short columns into whole head columns.

    A head column (the wells under the channels, ``stride`` apart) that holds at least
    ``partial_min`` of the wash's wells but not all of its wells is completed when every
    missing well is free (see the module's docstring); others stay as they are.
    """
    found = _wide(ctx) if ctx.whole_columns else None
    if found is None or not wells:
        return []
    wide, stride = found
    if too_small_for(wide, volume):
        return []
    plate = ctx.layout.plate
    used = set(ctx.layout.used_wells()) | _named_by_steps(ctx)
    target = set(wells)
    lines: dict[tuple[int, int], list[str]] = {}
    for well in wells:
        row, column = plate.position(well)
        lines.setdefault((row % stride, column), []).append(well)
    extra: list[str] = []
    for (offset, column), members in sorted(lines.items()):
        if len(members) >= wide.channels or len(members) < (wide.partial_min or 2):
            continue
        line = [f"{row_name(offset + k * stride)}{column + 1}" for k in range(wide.channels)]
        missing = [w for w in line if w not in target]
        if all(w not in used and ctx.volume(w) <= EPSILON for w in missing):
            extra += missing
    return extra


def emptying_blocks(ctx: CompileContext, wells: list[str], volumes: dict[str, float]
                    ) -> list[tuple[Head, list[list[str]]]]:
    """Head blocks that empty ``wells`` before the first cycle, short columns partial.

    As :func:`plateflow.compile.liquid.blocks_by_volume`, but a column the wide head
    reaches in part goes to a partial pickup (where the platform has one and it pays)
    rather than well by well: those tips are dropped after, not parked.
    """
    classes: dict[float, list[str]] = {}
    for well in wells:
        classes.setdefault(round(volumes[well], 6), []).append(well)
    blocks: dict[str, tuple[Head, list[list[str]]]] = {}
    for members in classes.values():
        # Every wash of an ELISA empties the same wells of the same volume: planned once
        # per compilation, as head_blocks plans a step's well set once.
        key = ("emptying", tuple(members), volumes[members[0]])
        planned = ctx.blocks.get(key)
        if planned is None:
            try:
                planned = ctx.blocks[key] = plan_blocks(
                    members, ctx.platform, ctx.layout.plate, volumes[members[0]],
                    partial=True)
            except PlatformError as exc:
                raise ctx.fail(str(exc)) from None
        for head, groups in planned:
            blocks.setdefault(head.name, (head, []))[1].extend(groups)
    return sorted(blocks.values(), key=lambda block: -block[0].channels)
