"""The liquid half of the Opentrons writer: flow rates per liquid kind, aspirations (an
emptying's over-aspiration margin), dispenses (onto cells: slowly, against the wall).

:class:`LiquidWriter` is mixed into the script writer (:mod:`plateflow.export.opentrons`);
the settings are the liquid-handling table's (``export/liquid_handling.yaml``).
"""

from __future__ import annotations

from plateflow.export import actions as act
from plateflow.export.actions import PLATE
from plateflow.export.emit import comment, literal, number
from plateflow.export.handling import Handling, handling_table, off_centre

WALL_HELPER = (
    "def at_wall(well, below_rim, fraction):",
    '    """A point ``below_rim`` mm (negative) under the rim of ``well``, ``fraction`` of its',
    "    radius off the centre toward the wall: onto cells the liquid runs down the wall",
    '    instead of striking the cell layer in the middle."""',
    "    radius = (well.diameter or well.width) / 2",
    "    return well.top(below_rim).move(types.Point(x=radius * fraction))",
    "", "",
    "def off_centre_bottom(well, height, fraction):",
    '    """A point ``height`` mm above the bottom of ``well``, ``fraction`` of its radius off',
    "    the centre toward the wall: medium is drawn off cells where it drains, not over the",
    '    middle of the cell layer."""',
    "    radius = (well.diameter or well.width) / 2",
    "    return well.bottom(height).move(types.Point(x=radius * fraction))",
    "", "")
"""The script's helper for a dispense against the well wall (written only where used)."""


def _rate(key: str, index: int, fraction: float, cap: float | None) -> str:
    """The script's expression for a flow rate: a fraction of the pipette's default, capped
    in µL/s where the kind has a ceiling (over cells: a 1000 µL channel's fraction is a jet)."""
    rate = f"default_rates[{key}][{index}] * {number(fraction)}"
    return f"min({rate}, {number(cap)})" if cap is not None else rate


def dispense_kinds(actions: list) -> dict[int, str]:
    """id of each aspiration -> the kind of the dispense after it by the same pipette."""
    pending: dict[str, act.Aspirate] = {}
    then: dict[int, str] = {}
    for a in actions:
        if isinstance(a, act.Aspirate):
            pending[a.pipette] = a
        elif isinstance(a, act.Dispense) and a.pipette in pending:
            then[id(pending.pop(a.pipette))] = a.kind
    return then


class LiquidWriter:
    """Flow rates, aspirations and dispenses of the Opentrons script writer."""

    lines: list[str]
    lowered: act.Lowered
    pipettes: dict[str, str]
    current_rates: dict[str, tuple[float, float]]
    then: dict[int, str]

    def line(self, text: str = "", depth: int = 1) -> None:  # pragma: no cover - the writer's
        raise NotImplementedError

    def where(self, labware: str, wells: tuple[str, ...], pipette: str = "") -> str:
        raise NotImplementedError  # pragma: no cover - the writer's

    def walls(self) -> bool:
        """Whether a well is dispensed into or emptied off its centre (onto or off cells):
        the script needs its ``at_wall`` and ``off_centre_bottom`` helpers."""
        return off_centre(self.lowered.actions)

    def rates(self, pipette: str, kind: str, then: str = "") -> Handling:
        """Set ``pipette``'s flow rates for liquid ``kind`` where they change; its settings.

        An aspiration sets both: its own kind's aspirate rate, and the dispense rate of the
        dispense that follows (``then``: onto cells its own kind, else the same one).
        """
        table = handling_table()
        handling = table.of(kind)
        then = then or kind
        after = table.of(then)
        wanted = (handling.aspirate_rate, after.dispense_rate, handling.max_aspirate_ul_s,
                  after.max_dispense_ul_s)
        if self.current_rates.get(pipette, (1.0, 1.0, None, None)) != wanted:
            var, key = self.pipettes[pipette], literal(pipette)
            self.line(f"{var}.flow_rate.aspirate = {_rate(key, 0, wanted[0], wanted[2])}  "
                      f"{comment(kind)}")
            self.line(f"{var}.flow_rate.dispense = {_rate(key, 1, wanted[1], wanted[3])}"
                      + (f"  {comment(then)}" if then != kind else ""))
            self.current_rates[pipette] = wanted
        return handling

    def aspirate(self, a: act.Aspirate) -> None:
        """From a source, or out of plate wells (emptying: the volume and its margin)."""
        handling = self.rates(a.pipette, a.kind, self.then.get(id(a), ""))
        where = self.where(a.labware, a.wells, a.pipette)
        if a.labware == PLATE and handling.aspirate_wall_offset is not None:
            where = (f"off_centre_bottom({where}, {number(handling.aspirate_height_mm)}, "
                     f"{number(handling.aspirate_wall_offset)})")
        elif a.labware == PLATE:
            where += f".bottom({number(handling.aspirate_height_mm)})"
        air = f"  # {number(a.volume_ul)} µL and {number(a.air_ul)} µL more: " \
            "the last drops, then air" if a.air_ul else ""
        self.line(f"{self.pipettes[a.pipette]}.aspirate({number(a.volume_ul + a.air_ul)}, "
                  f"{where}){air}")

    def dispense(self, a: act.Dispense) -> None:
        """Into liquid from the top of the well (the tip comes back clean); onto cells at a
        point near the rim, off the centre toward the wall (the script's ``at_wall``)."""
        handling = handling_table().of(a.kind)  # its rate was set with the aspiration
        where = self.where(a.labware, a.wells, a.pipette)
        if a.labware == PLATE and handling.wall_offset is not None:
            where = (f"at_wall({where}, {number(handling.dispense_top_mm)}, "
                     f"{number(handling.wall_offset)})")
        elif a.above:
            where += ".top()"
        elif a.contact:  # a drop that hangs from higher up: to the bottom, in contact
            where += f".bottom({number(handling_table().contact_bottom_mm)})"
        self.line(f"{self.pipettes[a.pipette]}.dispense({number(a.volume_ul + a.air_ul)}, "
                  f"{where})")
        if (a.above or handling.wall_offset is not None) and handling.blow_out:
            self.line(f"{self.pipettes[a.pipette]}.blow_out()")  # no drop left on the tip
        if a.touch_off:
            # a drop of a few µL stays on the tip: the wall takes it, below the rim
            below = handling_table().touch_off_below_rim_mm
            self.line(f"{self.pipettes[a.pipette]}.touch_tip("
                      f"{self.where(a.labware, a.wells, a.pipette)}, v_offset={number(-below)})")
