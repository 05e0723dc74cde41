"""A dispense's drop that stays on the tip: the well would get nothing.

A dispense from the top of a well (``DISPENSE above``) of a volume the tip's end holds by
surface tension (``hanging_drop_ul`` of the handling table, per tip capacity) leaves the
drop hanging on the tip unless the tip is then touched on the well's wall (``touch_off``,
where the platform's head can: ``liquid_handler.touch_off``).  The simulator refuses it, as
the compiler never emits it (compile/drops.py): its ledger would credit the well with
liquid that went back to the tip waste.  Wells that hold cells are dispensed into down the
wall, which takes the drop.
"""

from __future__ import annotations

from plateflow.model.handling import drop_hangs
from plateflow.simulate.partial_tips import Rejected
from plateflow.simulate.state import RobotState


def check_drop(state: RobotState, capacity: float, volume: float, above: bool,
               touch_off: bool, wells: list[str]) -> None:
    """Refuse a touch-off the platform cannot do, one without a dispense from the top, or a
    dispense from the top of ``volume`` µL that stays on a ``capacity`` µL tip."""
    if touch_off:
        if not above:
            raise Rejected("a touch-off follows a dispense from the top of the wells: set "
                           "above (a dispense in contact leaves no drop to touch off)")
        if not state.platform.handlers.liquid_handler.touch_off:
            raise Rejected(f"platform {state.platform.id}'s head cannot touch a tip off on "
                           "the well's wall: dispense in contact with the well's contents")
        return
    if not above or not drop_hangs(volume, capacity, state.plate.size):
        return
    if state.over_cells and not state.over_cells.isdisjoint(wells):
        return
    how = ("touch the tip off on the wall (touch_off)"
           if state.platform.handlers.liquid_handler.touch_off
           else "dispense in contact with the well's contents, then take fresh tips")
    raise Rejected(f"{volume:g} µL dispensed from the top of well {wells[0]} stays on the "
                   f"{capacity:g} µL tip (the well gets nothing): {how}")
