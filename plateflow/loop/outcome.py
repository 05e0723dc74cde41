"""The outcome of a run record (see :class:`plateflow.model.outcome.Outcome`).

A run that did not pass (an error remains) is REFUSED; a passed run whose final verdict
still has warnings NEEDS REVIEW; a passed run without warnings is VERIFIED.  Only a
VERIFIED run, or a NEEDS REVIEW run whose warnings were all acknowledged, is released.
"""

from __future__ import annotations

from plateflow.loop.record import RunRecord
from plateflow.model.outcome import Outcome


def record_outcome(record: RunRecord) -> Outcome:
    """The run's outcome, from its final attempt's findings."""
    if record.verification is not None:
        return record.verification
    final = record.final
    if not record.passed or final is None:
        return Outcome.REFUSED
    return Outcome.from_severities(f.severity for f in final.findings)


def warnings_of(record: RunRecord) -> list[str]:
    """The final attempt's warnings, one line each (what an approval must acknowledge)."""
    final = record.final
    return [f.line() for f in final.findings if f.severity == "warning"] if final else []


def releasable(record: RunRecord) -> bool:
    """VERIFIED, or NEEDS REVIEW with every warning acknowledged."""
    outcome = record_outcome(record)
    if outcome is Outcome.VERIFIED:
        return True
    if outcome is Outcome.NEEDS_REVIEW:
        return set(warnings_of(record)) <= set(record.acknowledged)
    return False
