"""A second plate on the deck: the source plate of a transfer well to well.

"Transfer 50 µL of supernatant from wells B2-G11 of the cell plate to the same wells of the
assay plate" (``DispenseStep.per_well_from``) moves each well of another plate into its twin.
Where the platform's sample rack is a source plate of the run plate's own format (bioforge:
8 x 12 wells beside a 96-well plate), that plate stands in the rack's place and well B2 of it
is rack well B2: the compiler holds each twin position for its well (``ctx.twins``), the
dispense draws every well from its twin with a fresh tip (:func:`plateflow.compile.liquid.
dispense`), and no two wells share a source, whatever names the layout gives replicates.
Elsewhere (no rack, another format, samples by hand, a twin position the text gave another
liquid) the step is left as a layout dispense and the validator says that the transfer is
done by hand (:mod:`plateflow.validate.plate_transfer`).
"""

from __future__ import annotations

from collections.abc import Callable

from plateflow.compile.context import CompileContext
from plateflow.errors import InputError
from plateflow.model.layout import PlateFormat
from plateflow.model.platform_reservoir import Reservoir
from plateflow.model.protocol import DispenseStep
from plateflow.model.quantities import resolve

__all__ = ["hold_source_plates", "twin_position"]

LiquidsOf = Callable[[CompileContext, DispenseStep, list[str]], dict[str, list[str]]]
"""Liquid -> wells of one dispense (:func:`plateflow.compile.reservoirs.layout_liquids` for a
layout dispense; built on that module, which imports this one)."""


def twin_position(grid: Reservoir, plate: PlateFormat, well: str) -> int | None:
    """The sample-rack position at the same row and column as plate ``well``, or None when
    the platform's rack (``grid.samples``) is not a plate of the run plate's format."""
    rack = grid.samples
    if rack is None or (rack.rows, rack.columns) != (plate.rows, plate.columns):
        return None
    row, column = plate.position(well)
    return grid.troughs + row * rack.columns + column + 1


def hold_source_plates(ctx: CompileContext, liquids_of: LiquidsOf) -> set[int]:
    """Hold the twin positions of every transfer well to well the rack can take; return the
    steps held.  ``liquids_of(ctx, step, wells)`` gives liquid -> wells for a step."""
    held: set[int] = set()
    if ctx.samples == "manual":
        return held  # the person pipettes the layout's liquids, this one too
    rack = ctx.platform.reservoir.samples
    for index, step in enumerate(ctx.protocol.instrument):
        if not isinstance(step, DispenseStep) or not step.per_well_from or rack is None:
            continue
        ctx.step = index
        try:
            volume = resolve(step.volume_ul) or 0.0
        except InputError:
            continue  # the dispense itself refuses it, with its step
        if volume + rack.dead_volume_ul > rack.capacity_ul:
            continue
        twins = _twins(ctx, liquids_of(ctx, step, ctx.select(step.target)))
        if twins is None:
            continue  # (the validator names the step as done by hand)
        for position, liquid in twins.values():
            ctx.reservoirs[position] = liquid
        ctx.twins[index] = {well: position for well, (position, _) in twins.items()}
        held.add(index)
        ctx.assume("source plate", step.per_well_from, "",
                   f"the {step.per_well_from} stands on the deck as the {rack.label}, well for "
                   f"well: each of its {len(twins)} wells goes to the same well of the plate "
                   "with a fresh tip, aspirated at the source plate's height (the robot does "
                   "not keep off the centre of the well, so mind cells on its bottom)",
                   source="source plate")
    return held


def _twins(ctx: CompileContext, liquids: dict[str, list[str]]
           ) -> dict[str, tuple[int, str]] | None:
    """Plate well -> (its twin position, its liquid); None when a well has no twin or the
    twin already holds another liquid (the text's own reservoir map)."""
    twins: dict[str, tuple[int, str]] = {}
    for liquid, wells in liquids.items():
        for well in wells:
            position = twin_position(ctx.platform.reservoir, ctx.layout.plate, well)
            known = ctx.reservoirs.get(position) if position is not None else None
            if position is None or (known is not None and known != liquid):
                return None
            twins[well] = (position, liquid)
    return twins
