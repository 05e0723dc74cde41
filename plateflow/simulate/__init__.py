"""The digital twin: run a command sequence against a platform's state.

``simulate(sequence, platform)`` folds the commands over the robot's state
(plate position and lid, tips and liquid on each head, every well and reservoir
volume, tips left, time) and stops at the first impossible command.

:func:`simulate` (the simulator and the platform model under it) is imported on first
use, so that reading a stored run's results (``plateflow runs``, the web review) does not
load the simulator with them (issue 15).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from plateflow.simulate.result import (
    BillOfMaterials,
    LedgerEntry,
    Rejection,
    ReservoirLoad,
    SimulationResult,
    WellLedger,
)

if TYPE_CHECKING:
    from plateflow.simulate.simulator import simulate


def __getattr__(name: str) -> Any:
    if name != "simulate":
        raise AttributeError(f"module 'plateflow.simulate' has no attribute {name!r}")
    value = importlib.import_module("plateflow.simulate.simulator").simulate
    globals()[name] = value  # later look-ups are plain attribute reads
    return value


__all__ = [
    "BillOfMaterials", "LedgerEntry", "Rejection", "ReservoirLoad", "SimulationResult",
    "WellLedger", "simulate",
]
