"""How the assay checks name a step and build a finding (one form for all of them).

A finding names the step as it is printed ("step [4] (dispense TMB)"), its 1-based number
and its source line, so that a person finds it in structured.txt and in the text.
"""

from __future__ import annotations

from typing import Any

from plateflow.validate.findings import Criterion, Finding, Location, Severity


def step_label(step: Any, index: int) -> str:
    """``step [N] (op reagent)`` for the step at 0-based ``index``."""
    reagent = getattr(step, "reagent", "")
    return f"step [{index + 1}] ({step.op}{' ' + reagent if reagent else ''})"


def step_location(step: Any, index: int) -> Location:
    """The step's index and the line of the text it came from."""
    span = getattr(step, "span", None)
    return Location(step=index, line=span.line if span is not None else None)


def assay_finding(check: str, criterion: Criterion, step: Any, index: int | None, message: str,
                  fix: str, severity: Severity = "error") -> Finding:
    """A finding of check ``assay.<check>`` at the step (or the whole run for None)."""
    location = step_location(step, index) if index is not None else Location()
    return Finding(criterion=criterion, check=f"assay.{check}", location=location,
                   message=message, fix=fix, severity=severity, source="assay")
