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
from plateflow.model.empty import empty_list
from plateflow.model.outcome import Outcome
from plateflow.store import RunStore
from plateflow.store import audit as audit_log
from plateflow.web.identity import audit, get_store
from plateflow.web.pipeline import ROBOTS, run_view
from plateflow.web.plan_digest import APPROVAL_ARTIFACT, approval_records, plan_digest
from plateflow.web.report import report_markdown
from plateflow.web.review import by_hand_view, verification_view
from plateflow.web.signoff import approved_runs, check_not_author, signer, signoff_view

router = APIRouter(prefix="/api/runs", tags=["runs"])

MEDIA = {".json": "application/json",
         ".md": "text/markdown; charset=utf-8", ".py": "text/x-python; charset=utf-8",
         ".txt": "text/plain; charset=utf-8"}


class ApproveRequest(BaseModel):
    """An approval names what the reviewer saw: the run and the digest of its plan."""

    model_config = ConfigDict(extra="forbid")
    by: str = Field(default="", max_length=80, description=(
        "Who approves (single-user server; with accounts the signed-in account signs)."))
    note: str = Field(default="", max_length=2000)
    run_id: str = Field(min_length=1, max_length=80, description="The run the page showed.")
    digest: str = Field(min_length=64, max_length=64,
                        description="sha256 of the commands.json the page showed.")
    acknowledged: list[str] = Field(
        default_factory=empty_list, max_length=500,
        description="Each warning of a NEEDS REVIEW run, as the page listed it.")


def review_view(store: RunStore, record: RunRecord, request: Request | None = None) -> dict:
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
    return view if request is None else signoff_view(request, record.id, view)


@router.get("")
def list_runs(request: Request, limit: int = Query(50, ge=1, le=500)) -> dict:
    """Newest runs first."""
    runs = get_store(request).list_runs(limit=limit)
    signed = approved_runs(request, [r.id for r in runs])  # a revoked approval is no approval
    return {"runs": [
        {"run_id": r.id, "created": r.created_at, "name": r.protocol_name, "outcome":
         r.outcome or "running", "passed": r.passed, "approved": signed.get(r.id, r.approved),
         "verification": r.verification,
         "parser": r.parser, "validator": r.validator, "attempts": r.attempts_used,
         "error": r.error}
        for r in runs]}


@router.get("/{run_id}")
def get_run(run_id: str, request: Request) -> dict:
    """Everything the review shows of one run (``run_id`` may be a unique prefix)."""
    store = get_store(request)
    return review_view(store, store.get_run(run_id), request)


def _refuse(message: str) -> None:
    raise HTTPException(409, message)


@router.post("/{run_id}/approve")
def approve_run(run_id: str, body: ApproveRequest, request: Request) -> dict:
    """Record who approved the run, when, its outcome, each acknowledged warning and the
    plan digest; refused when the run or the digest is not the one the page showed, when
    the run is REFUSED, when a NEEDS REVIEW warning was not acknowledged, when it has a live
    approval already, and (with accounts) when the signer made the run."""
    store = get_store(request)
    record = store.get_run(run_id)
    name, role, authenticated = signer(request, body.by)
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
    live = audit_log.live_approval(store, record.id)
    if live is not None:
        _refuse(f"run {record.id} is approved already (by {live.account} at {live.at}): "
                "revoke that approval first to sign it again")
    check_not_author(request, record.id, name)
    approval = store.approve(record.id, name, note=body.note,
                             acknowledge_warnings=outcome is Outcome.NEEDS_REVIEW)
    signed = audit_log.sign(store, record.id, "approved", name, role=role,
                            authenticated=authenticated, digest=digest, outcome=outcome.value,
                            acknowledged=warnings, reason=body.note)
    audit(request, "approve", record.id, f"signoff {signed.id}, {outcome.value}, plan "
          f"{digest[:12]}, {len(warnings)} warning(s) acknowledged", who=name)
    if warnings:
        record.acknowledged = sorted(set(record.acknowledged) | set(warnings))
        store.save_run(record)
    store.attach(record.id, APPROVAL_ARTIFACT, {
        "by": approval.approver, "at": approval.approved_at or now_iso(),
        "outcome": outcome.value, "acknowledged": warnings, "digest": digest,
        "approval_id": approval.id, "note": body.note, "signoff_id": signed.id,
        "authenticated": authenticated}, created_by="web")
    return review_view(store, store.get_run(record.id), request)


class ReasonRequest(BaseModel):
    """A rejection or a revocation: the run the page showed and why."""

    model_config = ConfigDict(extra="forbid")
    by: str = Field(default="", max_length=80, description="Who (single-user server only).")
    run_id: str = Field(min_length=1, max_length=80)
    reason: str = Field(min_length=1, max_length=2000)
    signoff_id: str = Field(default="", max_length=40,
                            description="The approval a revocation withdraws.")


def _reasoned(run_id: str, body: ReasonRequest, request: Request) -> tuple:
    store = get_store(request)
    record = store.get_run(run_id)
    if body.run_id != record.id:
        _refuse(f"the request names run {body.run_id} but was sent for run {record.id}: "
                "reload the review")
    if not body.reason.strip():
        raise HTTPException(400, "give a reason: the audit trail records why")
    return store, record, signer(request, body.by)


@router.post("/{run_id}/reject")
def reject_run(run_id: str, body: ReasonRequest, request: Request) -> dict:
    """Record that a reviewer rejected the run, with the reason."""
    store, record, (name, role, authenticated) = _reasoned(run_id, body, request)
    signed = audit_log.sign(store, record.id, "rejected", name, role=role,
                            authenticated=authenticated, digest=plan_digest(store, record) or "",
                            outcome=record_outcome(record).value, reason=body.reason)
    store.approve(record.id, name, note=body.reason, decision="rejected")
    audit(request, "reject", record.id, f"signoff {signed.id}: {body.reason}", who=name)
    return review_view(store, store.get_run(record.id), request)


@router.post("/{run_id}/revoke")
def revoke_approval(run_id: str, body: ReasonRequest, request: Request) -> dict:
    """Withdraw the run's live approval by a later record (the approval itself stays)."""
    store, record, (name, role, authenticated) = _reasoned(run_id, body, request)
    live = audit_log.live_approval(store, record.id)
    if live is None:
        _refuse(f"run {record.id} has no live approval to revoke")
    target = body.signoff_id or live.id
    signed = audit_log.sign(store, record.id, "revoked", name, role=role,
                            authenticated=authenticated, digest=live.digest,
                            outcome=live.outcome, reason=body.reason, revokes=target)
    audit(request, "revoke", record.id, f"signoff {signed.id} revokes {target}: {body.reason}",
          who=name)
    return review_view(store, store.get_run(record.id), request)


@router.get("/{run_id}/download/{name}")
def download(run_id: str, name: str, request: Request) -> Response:
    """One output file of a run; unverified ones say so in their name and their text."""
    store = get_store(request)
    record = store.get_run(run_id)
    status = "verified" if releasable(record) else "UNVERIFIED"
    stem, _, ext = name.rpartition(".")
    filename = f"{record.id}-{stem}-{status}.{ext}"
    robot = name.startswith("robot-") and name.endswith(".py")
    response = _download(store, record, name, filename, robot)
    audit(request, "export" if robot else "download", record.id, f"{name} ({status})")
    return response


def _download(store: RunStore, record: RunRecord, name: str, filename: str,
              robot: bool) -> Response:
    if name == "report.md":
        text = report_markdown(record, store.approvals(record.id),
                               approval_records(store, record.id))
        return _file(text.encode("utf-8"), filename)
    with tempfile.TemporaryDirectory(prefix="plateflow-web-") as folder:
        if robot:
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

