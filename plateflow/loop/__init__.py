"""The dual-agent self-correction loop and its run records.

The loop itself (:mod:`plateflow.loop.engine`: parser, compiler, simulator and
validators) is imported on first use of one of its names, so that a module that needs
only the run records (the run store, ``plateflow runs``, the compiler's trace) does not
load the whole pipeline with them.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from plateflow.loop.record import (
    FINAL_FAIL,
    AttemptRecord,
    Latency,
    RunRecord,
    outcome_name,
)
from plateflow.loop.release import register_release_hook, release

if TYPE_CHECKING:
    from plateflow.loop.engine import MAX_ATTEMPTS, Progress, new_run_id, translate

_ENGINE = frozenset({"MAX_ATTEMPTS", "Progress", "new_run_id", "translate"})


def __getattr__(name: str) -> Any:
    if name not in _ENGINE:
        raise AttributeError(f"module 'plateflow.loop' has no attribute {name!r}")
    value = getattr(importlib.import_module("plateflow.loop.engine"), name)
    globals()[name] = value  # later look-ups are plain attribute reads
    return value


__all__ = [
    "FINAL_FAIL", "MAX_ATTEMPTS", "AttemptRecord", "Latency", "Progress", "RunRecord",
    "new_run_id", "outcome_name", "register_release_hook", "release", "translate",
]
