"""Run endpoints: history from the run store, one run's review, approval, downloads.

Downloads are the files ``plateflow translate`` writes (via
:func:`plateflow.loop.outputs.write_outputs`, so a failed run's files carry the same
NOT VERIFIED headers), the Markdown report, and, for a verified run only, robot
scripts from :func:`plateflow.export.export_protocol` (Opentrons, PyLabRobot).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from fastapi import APIRouter, HTTPException, Query, Request
from fastapi.responses import Response
from pydantic import BaseModel, ConfigDict, Field

from plateflow.loop.outcome import record_outcome, releasable, warnings_of
from plateflow.loop.outputs import write_outputs
from plateflow.loop.record import RunRecord, now_iso
from plateflow.model.outcome import Outcome
from plateflow.store import RunStore
from plateflow.web.pipeline import ROBOTS, run_view
from plateflow.web.plan_digest import APPROVAL_ARTIFACT, approval_records, plan_digest
from plateflow.web.report import report_markdown
from plateflow.web.review import by_hand_view, verification_view

router = APIRouter(prefix="/api/runs", tags=["runs"])

MEDIA = {".json": "application/json",
         ".md": "text/markdown; charset=utf-8", ".py": "text/x-python; charset=utf-8",
         ".txt": "text/plain; charset=utf-8"}


def get_store(request: Request) -> RunStore:
    """The app's run store, opened once (it opens a short connection per operation)."""
    state = request.app.state
    if getattr(state, "store", None) is None:
        state.store = RunStore(state.settings.store_path)
    return state.store


class ApproveRequest(BaseModel):
    """An approval names what the reviewer saw: the run and the digest of its plan."""

    model_config = ConfigDict(extra="forbid")
    by: str = Field(min_length=1, max_length=80, description="Who approves.")
    note: str = Field(default="", max_length=2000)
    run_id: str = Field(min_length=1, max_length=80, description="The run the page showed.")
    digest: str = Field(min_length=64, max_length=64,
                        description="sha256 of the commands.json the page showed.")
    acknowledged: list[str] = Field(
        default_factory=list, max_length=500,
        description="Each warning of a NEEDS REVIEW run, as the page listed it.")


def review_view(store: RunStore, record: RunRecord) -> dict:
    """The run view plus what a review needs to be trusted and redone: the outcome with the
    warnings to acknowledge, the plan digest, the approvals' details and the run's inputs."""
    view = run_view(record, store.approvals(record.id))
    view["verification"] = verification_view(record)
    view["releasable"] = releasable(record)
    view["digest"] = plan_digest(store, record)
    view["approvals"] = approval_records(store, record.id)
    view["user_values"] = list(record.user_values)
    final = record.final
    view["by_hand"] = by_hand_view(final.sequence if final else None)
    view["source"] = {
        "text": record.protocol_text, "name": record.protocol_name,
        "layout": record.layout.model_dump(mode="json"), "parser": record.parser,
        "validator": record.validator, "attempts": record.attempts_max,
    }
    return view


@router.get("")
def list_runs(request: Request, limit: int = Query(50, ge=1, le=500)) -> dict:
    """Newest runs first."""
    runs = get_store(request).list_runs(limit=limit)
    return {"runs": [
        {"run_id": r.id, "created": r.created_at, "name": r.protocol_name, "outcome":
         r.outcome or "running", "passed": r.passed, "approved": r.approved,
         "verification": r.verification,
         "parser": r.parser, "validator": r.validator, "attempts": r.attempts_used,
         "error": r.error}
        for r in runs]}


@router.get("/{run_id}")
def get_run(run_id: str, request: Request) -> dict:
    """Everything the review shows of one run (``run_id`` may be a unique prefix)."""
    store = get_store(request)
    return review_view(store, store.get_run(run_id))


def _refuse(message: str) -> None:
    raise HTTPException(409, message)


@router.post("/{run_id}/approve")
def approve_run(run_id: str, body: ApproveRequest, request: Request) -> dict:
    """Record who approved the run, when, its outcome, each acknowledged warning and the
    plan digest; refused when the run or the digest is not the one the page showed, when
    the run is REFUSED, and when a NEEDS REVIEW warning was not acknowledged."""
    store = get_store(request)
    record = store.get_run(run_id)
    if body.run_id != record.id:
        _refuse(f"the approval names run {body.run_id} but was sent for run {record.id}: "
                "reload the review and approve the run it shows")
    digest = plan_digest(store, record)
    if digest is None or body.digest != digest:
        _refuse(f"run {record.id}'s plan is not the one the page showed (digest "
                f"{body.digest[:12]}, stored {(digest or 'none')[:12]}): reload the review")
    outcome = record_outcome(record)
    if outcome is Outcome.REFUSED:
        _refuse(f"run {record.id} is REFUSED: fix the errors it lists and translate again")
    warnings = warnings_of(record)
    missing = [w for w in warnings if w not in body.acknowledged]
    if outcome is Outcome.NEEDS_REVIEW and missing:
        _refuse(f"run {record.id} NEEDS REVIEW: acknowledge each warning before approving "
                f"({len(missing)} not acknowledged, first: {missing[0]})")
    approval = store.approve(record.id, body.by, note=body.note,
                             acknowledge_warnings=outcome is Outcome.NEEDS_REVIEW)
    if warnings:
        record.acknowledged = sorted(set(record.acknowledged) | set(warnings))
        store.save_run(record)
    store.attach(record.id, APPROVAL_ARTIFACT, {
        "by": approval.approver, "at": approval.approved_at or now_iso(),
        "outcome": outcome.value, "acknowledged": warnings, "digest": digest,
        "approval_id": approval.id, "note": body.note}, created_by="web")
    return review_view(store, store.get_run(record.id))


@router.get("/{run_id}/download/{name}")
def download(run_id: str, name: str, request: Request) -> Response:
    """One output file of a run; unverified ones say so in their name and their text."""
    store = get_store(request)
    record = store.get_run(run_id)
    status = "verified" if releasable(record) else "UNVERIFIED"
    stem, _, ext = name.rpartition(".")
    filename = f"{record.id}-{stem}-{status}.{ext}"
    if name == "report.md":
        text = report_markdown(record, store.approvals(record.id),
                               approval_records(store, record.id))
        return _file(text.encode("utf-8"), filename)
    with tempfile.TemporaryDirectory(prefix="plateflow-web-") as folder:
        if name.startswith("robot-") and name.endswith(".py"):
            return _robot_script(record, name.removeprefix("robot-").removesuffix(".py"),
                                 Path(folder))
        written = write_outputs(record, Path(folder))
        files = {p.name: p for p in written.files}
        if name not in files:
            raise HTTPException(404, f"run {record.id} has no {name} (available: "
                                     f"{', '.join(sorted(files))}, report.md)")
        return _file(files[name].read_bytes(), filename)


def _robot_script(record: RunRecord, platform_id: str, folder: Path) -> Response:
    """The verified protocol exported for a robot backend (re-compiled and re-simulated)."""
    final = record.final
    if not releasable(record) or final is None or final.protocol is None:
        raise HTTPException(409, f"run {record.id} is {record_outcome(record).label}: robot "
                                 "scripts are only made from a VERIFIED run or a NEEDS REVIEW "
                                 "run whose warnings were acknowledged at approval")
    if platform_id not in ROBOTS:
        raise HTTPException(404, f"no robot backend {platform_id!r} (use one of "
                                 f"{', '.join(ROBOTS)})")
    from plateflow.export import export_protocol

    # The reviewed commands, not a new plan (same digest, volumes and positions).
    sequence = final.sequence if (final.sequence is not None
                                  and final.sequence.platform == platform_id) else None
    path = export_protocol(final.protocol, record.layout, platform_id,
                           folder / f"{platform_id}.py", tip_policy=record.tip_policy,
                           sequence=sequence,
                           outcome=f"{record_outcome(record).label}, run {record.id}")
    return _file(path.read_bytes(), f"{record.id}-{platform_id}-verified.py")


def _file(data: bytes, filename: str) -> Response:
    media = MEDIA.get(Path(filename).suffix, "application/octet-stream")
    safe = "".join(ch for ch in filename if ch.isalnum() or ch in "-_.")
    return Response(data, media_type=media,
                    headers={"content-disposition": f'attachment; filename="{safe}"'})

