"""The plate's starting state: what wells hold before the first command.

``StructuredProtocol.plate_start`` (cells seeded the day before in 100 µL medium, a
pre-coated plate) and the layout's ``start``/``start_volume_ul`` columns say what a
person put on the plate before the run.  :func:`seed_plate` puts those volumes in the
compiler's wells and in ``preloaded`` (with their liquids in ``preloaded_liquids``),
which the simulator, the bill of materials and every robot export already start from.
A layout value wins over the text for its well: it is the more specific statement.

Each start is also an assumption line, because the robot cannot see what the plate
holds: the user is told what to put on the deck.
"""

from __future__ import annotations

from plateflow.compile.context import EPSILON, CompileContext
from plateflow.compile.group_targets import resolve_selection
from plateflow.errors import CompileError, LayoutError
from plateflow.model.commands import Assumption
from plateflow.model.plate_start import PlateStart
from plateflow.model.selection import WellSelection

SOURCE = "plate start"
"""``Assumption.source`` of a plate-start line."""


def declared(ctx: CompileContext) -> bool:
    """True when the text or the layout says which wells hold liquid at the start: a well
    outside that start then holds none, and a removal from it is refused.  A coating alone
    says nothing of liquid (a kit's plate may hold a storage buffer the text removes)."""
    return any(s.holds_liquid() for s in ctx.protocol.plate_start) or any(
        item.start is not None for item in ctx.layout.wells)


def _where(start: PlateStart) -> str:
    return f"the plate start on line {start.line}" if start.line else "the plate start"


def _wells(ctx: CompileContext, start: PlateStart) -> list[str]:
    target = start.target
    try:
        if isinstance(target, WellSelection):
            wells = resolve_selection(ctx.layout, target)
        else:
            wells = ctx.layout.select(target)
    except LayoutError as exc:
        raise CompileError(f"{_where(start)}: {exc}") from None
    if not wells:
        raise CompileError(f"{_where(start)} names {target!r}, which selects no well of the "
                           "layout: list the wells or give the layout those roles")
    if isinstance(target, WellSelection | list) and not ctx.layout.is_default:
        # "rows B-D hold the doses, column 11 the blank": the text's rows and columns are
        # the plate's, the layout says which of their wells are used (it is the more
        # specific statement, as for its own start columns)
        used = set(ctx.layout.used_wells())
        outside = [well for well in wells if well not in used]
        if outside and len(outside) < len(wells):
            wells = [well for well in wells if well in used]
            ctx.assumptions.append(Assumption(
                step=0, parameter="plate start", value=len(wells), unit="wells",
                source=SOURCE, message=f"{_where(start)} names {_span(outside, ctx)} that the "
                f"layout leaves empty: only its used wells ({_span(wells, ctx)}) are taken to "
                f"hold {start.label()}; give those wells a role if they hold it too"))
    return wells


def _span(wells: list[str], ctx: CompileContext) -> str:
    """``B2-G11 (60 wells)`` for a block of wells, else the first few and a count."""
    order = ctx.layout.plate.order()
    ordered = sorted(wells, key=order.__getitem__)
    if len(ordered) <= 4:
        return ", ".join(ordered)
    return f"{ordered[0]} ... {ordered[-1]} ({len(ordered)} wells)"


def seed_plate(ctx: CompileContext) -> None:
    """Fill the wells with the plate start before the first step (see the module doc)."""
    state: dict[str, tuple[str, float]] = {}
    for start in ctx.protocol.plate_start:
        wells = _wells(ctx, start)
        if start.how == "seeded" or "cell" in start.on.lower():
            ctx.over_cells.update(wells)  # adherent cells: a robot empties them gently
        if not start.holds_liquid():
            _note(ctx, start, wells, f"the plate comes {start.coat_text()} "
                  f"({_span(wells, ctx)})")
            continue
        if start.volume_ul is None:
            raise CompileError(
                f"{_where(start)} says the wells already hold {start.label()} but not how "
                "much: state the volume per well (e.g. 'seeded in 100 µL medium') or give "
                "the layout a start_volume_ul column")
        for well in wells:
            liquid = start.label()
            if start.from_layout:
                item = ctx.layout.get(well)
                liquid = item.liquid() if item is not None and item.liquid() else liquid
            state[well] = (liquid, start.volume_ul)
        volume = f"{start.volume_ul:g} µL/well of {start.label()}"
        _note(ctx, start, wells, f"{volume} in {_span(wells, ctx)}, {_HOW[start.how]}")
    changed: list[str] = []  # wells the layout's start column sets otherwise than the text
    for item in ctx.layout.wells:
        if item.start is None:
            continue
        volume = item.start_volume_ul
        if volume is None:
            if item.well not in state:
                raise CompileError(
                    f"layout well {item.well}: start '{item.start}' has no start_volume_ul: "
                    "give the µL it holds before the run (0 for a coating with no liquid "
                    "over it)")
            volume = state[item.well][1]
        if state.get(item.well) != (item.start, volume):
            changed.append(item.well)
        if "cell" in item.start.lower():  # "medium over cells": emptied gently, kept wet
            ctx.over_cells.add(item.well)
        state[item.well] = (item.start, volume)
    if changed:
        ctx.assumptions.append(Assumption(
            step=0, parameter="plate start", value=len(changed), unit="wells", source=SOURCE,
            message=f"before the run: {_span(changed, ctx)} hold what the layout's start "
                    "column says (it wins over the text for its wells): the robot cannot "
                    "check it, so put that plate on the deck as it is"))
    capacity = ctx.well_capacity
    for well, (liquid, volume) in state.items():
        if volume > capacity + EPSILON:
            raise CompileError(f"the plate start puts {volume:g} µL in well {well}, more "
                               f"than its {capacity:g} µL: correct the starting volume")
        if volume <= EPSILON:
            continue  # cells or a coating with no liquid: nothing for a tip to meet
        ctx.volumes[well] = volume
        ctx.preloaded[well] = volume
        ctx.preloaded_liquids[well] = liquid


_HOW = {"seeded": "seeded before the run", "coated": "prepared before the run",
        "by hand": "pipetted by hand before the run", "layout": "as the layout says"}


def _note(ctx: CompileContext, start: PlateStart, wells: list[str], what: str) -> None:
    source = f" (line {start.line})" if start.line else ""
    ctx.assumptions.append(Assumption(
        step=0, parameter="plate start", value=len(wells), unit="wells", source=SOURCE,
        message=f"before the run{source}: {what}: the robot cannot check it, so put that "
                "plate on the deck as it is"))
