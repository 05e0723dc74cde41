"""Liquid-handling settings per kind of liquid (moved to :mod:`plateflow.model.handling`,
which the simulator's clock reads too; the table stays ``liquid_handling.yaml`` here)."""

from __future__ import annotations

from plateflow.model.handling import (
    DEFAULT_KIND,
    EMPTYING,
    EMPTYING_CELLS,
    Handling,
    HandlingTable,
    KindWords,
    handling_table,
)

__all__ = ["DEFAULT_KIND", "EMPTYING", "EMPTYING_CELLS", "Handling", "HandlingTable",
           "KindWords", "handling_table"]
