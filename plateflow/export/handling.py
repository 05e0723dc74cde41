"""Liquid-handling settings per kind of liquid (moved to :mod:`plateflow.model.handling`,
which the simulator's clock reads too; the table stays ``liquid_handling.yaml`` here)."""

from __future__ import annotations

from collections.abc import Iterable

from plateflow.export import actions as act
from plateflow.model.handling import (
    DEFAULT_KIND,
    EMPTYING,
    EMPTYING_CELLS,
    Handling,
    HandlingTable,
    KindWords,
    handling_table,
)


def off_centre(actions: Iterable[object]) -> bool:
    """Whether a plate well is dispensed into or emptied off its centre (onto or off
    cells): the script then needs its helpers for points toward the wall."""
    table = handling_table()
    return any(
        isinstance(a, act.Dispense) and a.labware == act.PLATE
        and table.of(a.kind).wall_offset is not None
        or isinstance(a, act.Aspirate) and a.labware == act.PLATE
        and table.of(a.kind).aspirate_wall_offset is not None
        for a in actions)


__all__ = ["DEFAULT_KIND", "EMPTYING", "EMPTYING_CELLS", "Handling", "HandlingTable",
           "KindWords", "handling_table", "off_centre"]
