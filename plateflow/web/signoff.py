"""Signed approvals in the web app: who may sign a run, and what the review shows of it.

With accounts the signer is the signed-in account (never a typed name), and the author
of a run (the account whose translate or edit event made it) cannot approve it unless
an admin allowed self-approval.  On a single-user server the signer is the typed name,
recorded as not authenticated.
"""

from __future__ import annotations

from fastapi import HTTPException, Request

from plateflow.store import accounts
from plateflow.store import audit as audit_log
from plateflow.web.identity import account, accounts_on, get_store


def signer(request: Request, typed: str) -> tuple[str, str, bool]:
    """(name, role, authenticated) of whoever signs this request."""
    user = account(request)
    if accounts_on(request) and user is not None:
        return user.name, user.role, True
    if not typed.strip():
        raise HTTPException(422, "type your name in “Approved by” first: the run store "
                                 "records who approved")
    return typed.strip(), "", False


def check_not_author(request: Request, run_id: str, name: str) -> None:
    """Refuse an approval by the run's own author unless self-approval is allowed."""
    if not accounts_on(request):
        return
    store = get_store(request)
    if audit_log.run_author(store, run_id) == name and \
            not accounts.self_approval_allowed(store):
        raise HTTPException(403, f"{name} made run {run_id}: another reviewer must approve "
                                 "it (an admin can allow self-approval)")


def signoff_view(request: Request, run_id: str, view: dict) -> dict:
    """Add the sign-offs to a review; a revoked approval no longer shows as the approval."""
    store = get_store(request)
    items = audit_log.signoffs(store, run_id)
    live = audit_log.live_of(items)
    view["signoffs"] = [s.model_dump() for s in items]
    view["author"] = audit_log.run_author(store, run_id)
    if items:  # runs approved before sign-offs existed keep their old approval
        view["approval"] = None if live is None else {
            "by": live.account, "at": live.at, "note": live.reason, "signoff_id": live.id,
            "authenticated": live.authenticated}
    return view


def approved_runs(request: Request, run_ids: list[str]) -> dict[str, bool]:
    """For a list of runs, whether each has a live approval (only runs with sign-offs)."""
    store = get_store(request)
    found = {}
    for run_id in run_ids:
        items = audit_log.signoffs(store, run_id)
        if items:
            found[run_id] = audit_log.live_of(items) is not None
    return found
