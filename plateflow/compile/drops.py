"""A drop too small to fall off the tip: touched off on the well's wall, or dispensed in contact.

A dispense from the top of a well (the tip stays out of what the well holds, so it may go
back to a shared source) delivers nothing when its volume is a drop that surface tension
holds on the tip's end (``hanging_drop_ul`` of the handling table, per tip capacity).  On a
platform whose head can touch the tip on the wall (``liquid_handler.touch_off``) the
dispense stays at the top and is followed by that touch (``DISPENSE touch_off``); on one
that cannot, it goes in contact with the well's bottom or contents, and the tips then
carry the well's contents: the caller replaces them before they draw again.

Wells that hold cells on their bottom are left as they are: a dispense onto cells goes
down the well's wall (the handling kind ``onto_cells``), which takes the drop, and a tip
in contact there would be over the monolayer.
"""

from __future__ import annotations

from plateflow.compile.context import CompileContext
from plateflow.model.handling import drop_hangs
from plateflow.model.platform import Head

NOTE = "small_drop"
"""The assumption parameter of a dispense whose drop would hang on the tip."""


def placement(ctx: CompileContext, head: Head, wells: list[str], volume: float,
              above: bool) -> tuple[bool, bool]:
    """``(above, touch_off)`` of a dispense of ``volume`` µL per well into ``wells`` with
    the tips on ``head``, where the caller wants it from above (``above``) or not."""
    if not above or not drop_hangs(volume, ctx.capacity(head), ctx.layout.plate.size):
        return above, False
    if ctx.over_cells and not ctx.over_cells.isdisjoint(wells):
        return True, False
    capacity = ctx.capacity(head)
    if ctx.platform.handlers.liquid_handler.touch_off:
        ctx.assume(NOTE, "touch off", "",
                   f"{volume:g} µL from the top of a well stays on a {capacity:g} µL tip: "
                   "each such dispense is followed by a touch of the tip on the well's "
                   "wall, above the liquid", source="platform default")
        return True, True
    ctx.assume(NOTE, "contact", "",
               f"{volume:g} µL from the top of a well stays on a {capacity:g} µL tip and "
               f"platform {ctx.platform.id} cannot touch a tip off: dispensed in contact with "
               "the wells' contents, fresh tips for each group of wells (never back to the "
               "source)", source="platform limit")
    return False, False
