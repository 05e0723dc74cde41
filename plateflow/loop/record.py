"""The run record: everything one translation did, attempt by attempt (provenance).

A :class:`RunRecord` is what the loop returns, what the run store keeps, what
``plateflow runs show/export`` prints and what the web app and the evaluation read.
Times are ISO 8601 with the UTC offset; latencies are seconds.
"""

from __future__ import annotations

import hashlib
from datetime import UTC, datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from plateflow.agents.base import CallRecord, Usage
from plateflow.model.commands import CommandSequence
from plateflow.model.empty import empty_dict, empty_list
from plateflow.model.layout import PlateLayout
from plateflow.model.outcome import Outcome
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate.result import SimulationResult
from plateflow.validate.findings import Finding, Verdict

Stage = Literal["parse", "compile", "simulate", "validate"]

FINAL_FAIL = "final fail"


def outcome_name(attempt: int | None) -> str:
    """ "1st pass", "2nd pass", "3rd pass", "4th pass"... or "final fail" for None."""
    if attempt is None:
        return FINAL_FAIL
    suffix = {1: "st", 2: "nd", 3: "rd"}.get(attempt if attempt < 20 else attempt % 10, "th")
    return f"{attempt}{suffix} pass"


def now_iso() -> str:
    """Local time with its UTC offset (the paper records call times with time zone)."""
    return datetime.now(UTC).astimezone().isoformat(timespec="milliseconds")


def sha256_text(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


class Latency(BaseModel):
    """Seconds spent per stage of one attempt."""

    model_config = ConfigDict(extra="forbid")

    parse_s: float = 0.0
    compile_s: float = 0.0
    simulate_s: float = 0.0
    validate_s: float = 0.0

    @property
    def total_s(self) -> float:
        return self.parse_s + self.compile_s + self.simulate_s + self.validate_s


class AttemptRecord(BaseModel):
    """One parse -> compile -> simulate -> validate pass."""

    model_config = ConfigDict(extra="forbid")

    number: int = Field(ge=1)
    started_at: str = Field(default_factory=now_iso)
    feedback: str = Field(default="", description="Review attached to this attempt's input.")
    passed: bool = False
    failed_stage: Stage | None = None
    error: str | None = None
    findings: list[Finding] = Field(default_factory=empty_list)
    verdict: Verdict | None = None
    protocol: StructuredProtocol | None = None
    sequence: CommandSequence | None = None
    simulation: SimulationResult | None = None
    calls: list[CallRecord] = Field(default_factory=empty_list)
    schema_failures: int = 0
    latency: Latency = Field(default_factory=Latency)
    parser_usage: Usage | None = None
    validator_usage: Usage | None = None
    cost_usd: float | None = None

    def summary(self) -> str:
        if self.passed:
            return f"attempt {self.number}: passed"
        where = self.failed_stage or "validate"
        errors = [f for f in self.findings if f.severity == "error"]
        detail = self.error or (errors[0].line() if errors else "")
        return f"attempt {self.number}: failed at {where} ({len(errors)} error(s)): {detail}"


class RunRecord(BaseModel):
    """A whole translation run."""

    model_config = ConfigDict(extra="forbid")

    id: str
    created_at: str = Field(default_factory=now_iso)
    finished_at: str | None = None
    protocol_name: str = ""
    protocol_text: str
    protocol_sha256: str
    layout: PlateLayout
    platform: str
    parser: str = Field(description="Parser spec string.")
    validator: str = Field(description='Validator spec ("rules" = symbolic only).')
    mapping: Literal["rules", "direct"] = "rules"
    tip_policy: str = "per-liquid"
    samples: str = Field(default="auto", description="Who dispenses the layout's standards "
                         "and samples: auto, robot or manual (compile option).")
    attempts_max: int = 3
    providers: dict[str, dict[str, Any]] = Field(
        default_factory=empty_dict,
        description="parser/validator -> provider, model, endpoint, SDK."
    )
    call_params: dict[str, Any] = Field(default_factory=empty_dict)
    plateflow_version: str = ""
    attempts: list[AttemptRecord] = Field(default_factory=empty_list)
    outcome: str | None = Field(default=None, description='"1st pass" ... or "final fail".')
    passed: bool = False
    verification: Outcome | None = Field(
        default=None, description="VERIFIED, NEEDS REVIEW or REFUSED (plateflow.model.outcome); "
        "None for a run recorded before the three outcomes existed.")
    user_values: list[str] = Field(
        default_factory=empty_list, description="Values the user gave for steps (--set/--params), "
        "as 'step [3] volume = 100 uL (given by the user)'.")
    acknowledged: list[str] = Field(
        default_factory=empty_list, description="The warnings a person acknowledged to release a "
        "NEEDS REVIEW run (their lines).")
    error: str | None = Field(default=None, description="Why the run stopped early, if it did.")
    notes: list[str] = Field(default_factory=empty_list)

    @property
    def final(self) -> AttemptRecord | None:
        """The passing attempt, else the last attempt that produced commands, else the last."""
        for attempt in self.attempts:
            if attempt.passed:
                return attempt
        with_output = [a for a in self.attempts if a.sequence is not None]
        if with_output:
            return with_output[-1]
        return self.attempts[-1] if self.attempts else None

    def usage(self) -> Usage:
        total = Usage()
        for attempt in self.attempts:
            for part in (attempt.parser_usage, attempt.validator_usage):
                if part is not None:
                    total = total + part
        return total

    def cost_usd(self) -> float | None:
        costs = [a.cost_usd for a in self.attempts if a.cost_usd is not None]
        return sum(costs) if costs else None
