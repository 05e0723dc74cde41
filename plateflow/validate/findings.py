"""Findings and verdicts: what a validator says about one translation attempt.

A finding is the paper's structured feedback: the error type (``criterion``), where
it is (``location``), what is wrong (``message``) and how to fix it (``fix``).  Step
and command indexes are 0-based in the data (matching ``Command.step``) and shown
1-based to people (``step [3]``, ``command #17``), as in the command listings.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.empty import empty_list

Criterion = Literal["completeness", "parameter_accuracy", "execution_order", "physical"]
CRITERIA: tuple[str, ...] = ("completeness", "parameter_accuracy", "execution_order", "physical")

Severity = Literal["error", "warning"]

VALIDATOR_ERROR = "validator-error"
"""``Finding.source`` of a validator model's failure to answer (not a finding about the
plan); kept here so that the loop reads it without loading the model-backed validator."""


class Location(BaseModel):
    """Where a finding points: an instrument step, a command, a line of the text."""

    model_config = ConfigDict(extra="forbid")

    step: int | None = Field(default=None, ge=0, description="0-based instrument step.")
    command: int | None = Field(default=None, ge=0, description="0-based command index.")
    line: int | None = Field(default=None, ge=1, description="1-based line of the text.")
    wells: list[str] = Field(default_factory=empty_list, description="Wells the finding names.")

    def __str__(self) -> str:
        parts = []
        if self.step is not None:
            parts.append(f"step [{self.step + 1}]")
        if self.command is not None:
            parts.append(f"command #{self.command + 1}")
        if self.line is not None:
            parts.append(f"line {self.line}")
        if self.wells:
            shown = ", ".join(self.wells[:8]) + (f" (+{len(self.wells) - 8})"
                                                  if len(self.wells) > 8 else "")
            parts.append(f"wells {shown}")
        return ", ".join(parts) if parts else "protocol"


class Finding(BaseModel):
    """One problem (or, with severity "warning", one doubt) about an attempt."""

    model_config = ConfigDict(extra="forbid")

    criterion: Criterion
    location: Location = Field(default_factory=Location)
    message: str
    fix: str = ""
    severity: Severity = "error"
    check: str = Field(default="", description="The check's id (docs/verification.md), "
                       'e.g. "assay.read_last"; empty for the older coverage checks.')
    source: str = Field(
        default="symbolic",
        description='Who found it: "symbolic", "compiler", "simulator", "parser", or '
        '"llm:<spec>".',
    )

    def line(self) -> str:
        """One human line, e.g. ``[parameter_accuracy] step [3]: ... -> fix: ...``."""
        text = f"[{self.check or self.criterion}] {self.location}: {self.message}"
        if self.fix:
            text += f" -> fix: {self.fix}"
        if self.severity == "warning":
            text = "warning " + text
        return text


class Verdict(BaseModel):
    """The outcome of validating one attempt: pass only when no error finding remains."""

    model_config = ConfigDict(extra="forbid")

    passed: bool
    findings: list[Finding] = Field(default_factory=empty_list)
    validators: list[str] = Field(default_factory=empty_list, description="Who took part.")
    notes: list[str] = Field(default_factory=empty_list)

    @property
    def errors(self) -> list[Finding]:
        return [f for f in self.findings if f.severity == "error"]

    @property
    def warnings(self) -> list[Finding]:
        return [f for f in self.findings if f.severity == "warning"]

    @classmethod
    def from_findings(cls, findings: Iterable[Finding], validator: str,
                      notes: Iterable[str] = ()) -> Verdict:
        items = list(findings)
        return cls(passed=not any(f.severity == "error" for f in items), findings=items,
                   validators=[validator], notes=list(notes))

    @classmethod
    def combine(cls, *verdicts: Verdict) -> Verdict:
        """All validators must pass; findings are concatenated in the order given."""
        return cls(
            passed=all(v.passed for v in verdicts),
            findings=[f for v in verdicts for f in v.findings],
            validators=[name for v in verdicts for name in v.validators],
            notes=[n for v in verdicts for n in v.notes],
        )


class ReviewFinding(BaseModel):
    """A finding as an LLM validator writes it (the wire format of its JSON reply)."""

    # defer_build: an offline translate never validates this model; it is built on first
    # use, not at import (issue 15)
    model_config = ConfigDict(extra="forbid", defer_build=True)

    criterion: Criterion
    location: Location = Field(default_factory=Location)
    message: str = Field(min_length=1)
    fix: str = ""


class ReviewReply(BaseModel):
    """The JSON object an LLM validator must answer with."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    passed: bool
    findings: list[ReviewFinding] = Field(default_factory=empty_list)


def render_feedback(findings: Iterable[Finding], attempt: int) -> str:
    """The review text attached to the next attempt's input (errors first)."""
    items = sorted(findings, key=lambda f: f.severity != "error")
    if not items:
        return ""
    lines = [f"Review of your answer in attempt {attempt}: {len(items)} problem(s) to fix."]
    lines += [f"{i}. {finding.line()}" for i, finding in enumerate(items, 1)]
    return "\n".join(lines)
