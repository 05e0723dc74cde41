"""The calibrants' concentrations in one unit, and a sample's dilution, as a layout gives them.

A layout may write its calibrants with units (``1000 pg/mL``); the curve needs one unit.
The plate's unit is the one most of its calibrants are written in (the first such in plate
order on a tie), or the unit the user asks for (``--unit``); calibrants written in another
unit of the same kind are converted (``0.5 ng/mL`` is ``500 pg/mL``).  Refused, with the
well named: a unit of another kind (``nM`` beside ``pg/mL``: no conversion without a molar
mass) and a bare number beside units (which unit?), except 0, which is 0 in any unit.
"""

from __future__ import annotations

from collections import Counter

from plateflow.errors import LayoutError
from plateflow.model.concentration import ConcentrationError
from plateflow.model.layout import WellAssignment


def plate_unit(calibrants: list[WellAssignment], asked: str = "") -> str | None:
    """The unit the curve is in: ``asked`` when the layout writes units, else the unit
    most calibrants are written in; None for a layout of bare numbers."""
    written = Counter(item.unit for item in calibrants if item.unit is not None)
    if not written:
        return None
    return asked or written.most_common(1)[0][0]


def in_plate_unit(calibrants: list[WellAssignment], unit: str | None) -> dict[str, float]:
    """Each calibrant well's concentration in ``unit`` (see the module doc)."""
    values: dict[str, float] = {}
    for item in calibrants:
        if item.concentration is None:
            continue
        if unit is not None and item.unit is None and item.concentration != 0:
            raise LayoutError(
                f"calibrant well {item.well} gives {item.concentration:g} with no unit while "
                f"other calibrants are in {unit}: write its unit ('{item.concentration:g} "
                f"{unit}')")
        try:
            values[item.well] = item.concentration_as(unit) or 0.0
        except ConcentrationError as exc:
            raise LayoutError(
                f"calibrant well {item.well}: {exc}; one standard curve needs calibrants of "
                "one kind (convert them in the layout)") from None
    return values


def group_name(item: WellAssignment) -> str:
    """A sample's or control's name in the results: its id, with its dilution when the
    layout gives one ('mouse1 1:100': each dilution is read on its own)."""
    name = item.sample or item.well
    return f"{name} 1:{item.dilution:g}" if item.dilution is not None else name
