"""The outcome of a run record (see :class:`plateflow.model.outcome.Outcome`)."""

from __future__ import annotations

from plateflow.loop.record import RunRecord
from plateflow.model.outcome import Outcome


def record_outcome(record: RunRecord) -> Outcome:
    """REFUSED unless the run passed; a passed run is VERIFIED."""
    return Outcome.VERIFIED if record.passed else Outcome.REFUSED
