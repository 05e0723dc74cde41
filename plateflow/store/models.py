"""What the run store returns besides run records: summaries, artifacts, approvals."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict


class RunSummary(BaseModel):
    """One line of ``plateflow runs list``."""

    # defer_build: an offline translate never validates this model; it is built on first
    # use, not at import (issue 15)
    model_config = ConfigDict(extra="forbid", defer_build=True)

    id: str
    created_at: str
    protocol_name: str
    protocol_sha256: str
    parser: str
    validator: str
    mapping: str
    outcome: str | None
    passed: bool
    attempts_used: int
    error: str | None
    approved: bool = False
    verification: str | None = None


class Artifact(BaseModel):
    model_config = ConfigDict(extra="forbid", defer_build=True)

    id: int
    run_id: str
    attempt: int | None
    name: str
    kind: str
    created_by: str
    created_at: str
    data: Any


class Approval(BaseModel):
    model_config = ConfigDict(extra="forbid", defer_build=True)

    id: int
    run_id: str
    approver: str
    decision: Literal["approved", "rejected"]
    note: str
    approved_at: str
