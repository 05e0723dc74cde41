"""Admin and audit endpoints: accounts, API tokens, the self-approval setting, the trail.

Admins manage accounts (``/api/admin/...``); reviewers and admins read the audit trail
(``/api/audit``, ``/api/audit.csv``).  On a single-user server the audit trail is
there too (its actor is ``local``); the account endpoints are not.
"""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, Query, Request
from fastapi.responses import Response
from pydantic import BaseModel, ConfigDict, Field

from plateflow.store import accounts
from plateflow.store import audit as audit_log
from plateflow.web.identity import accounts_on, actor, audit, get_store

router = APIRouter(prefix="/api", tags=["admin"])


def _need_accounts(request: Request) -> None:
    if not accounts_on(request):
        raise HTTPException(404, "this server has no accounts (single-user mode): start it "
                                 "with --accounts or on a shared address to manage users")


@router.get("/admin/users")
def list_users(request: Request) -> dict:
    """Every account with its role and how many live API tokens it has."""
    _need_accounts(request)
    store = get_store(request)
    return {"users": [{**u.model_dump(), "tokens": accounts.token_count(store, u.name)}
                      for u in accounts.list_users(store)]}


class NewUser(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = Field(min_length=1, max_length=64)
    role: str = Field(default="author", max_length=20)
    password: str = Field(min_length=1, max_length=1000)


@router.post("/admin/users", status_code=201)
def add_user(body: NewUser, request: Request) -> dict:
    """Create an account (the admin hands its password to its owner)."""
    _need_accounts(request)
    user = accounts.add_user(get_store(request), body.name, body.role, body.password,
                             by=actor(request))
    audit(request, "user_add", user.name, f"role {user.role}")
    return user.model_dump()


class NewToken(BaseModel):
    model_config = ConfigDict(extra="forbid")
    label: str = Field(default="", max_length=200)


@router.post("/admin/users/{name}/token", status_code=201)
def add_token(name: str, body: NewToken, request: Request) -> dict:
    """Make an API token for ``name``: shown in this answer only, stored as its hash."""
    _need_accounts(request)
    token = accounts.add_token(get_store(request), name, body.label)
    audit(request, "token_add", name, body.label)
    return {"name": name, "token": token,
            "note": "shown once: keep it in the script's secret store"}


class AdminSettings(BaseModel):
    model_config = ConfigDict(extra="forbid")
    self_approval: bool


@router.get("/admin/settings")
def get_settings(request: Request) -> dict:
    _need_accounts(request)
    return {"self_approval": accounts.self_approval_allowed(get_store(request))}


@router.post("/admin/settings")
def set_settings(body: AdminSettings, request: Request) -> dict:
    """Allow or forbid the author of a run to approve it (forbidden by default)."""
    _need_accounts(request)
    accounts.set_self_approval(get_store(request), body.self_approval)
    audit(request, "settings", "self_approval", "on" if body.self_approval else "off")
    return {"self_approval": body.self_approval}


@router.get("/audit")
def audit_events(request: Request, run: str = Query("", max_length=80),
                 kind: str = Query("", max_length=20), who: str = Query("", max_length=64),
                 limit: int = Query(500, ge=1, le=10_000)) -> dict:
    """The newest ``limit`` events, oldest first, and whether the hash chain holds."""
    store = get_store(request)
    rows = audit_log.events(store, obj=run or None, kind=kind or None, actor=who or None,
                            limit=limit)
    broken = audit_log.verify_chain(store)
    return {"events": [e.model_dump() for e in rows], "kinds": list(audit_log.KINDS),
            "chain_intact": not broken, "broken_at": broken[:20]}


@router.get("/audit.csv")
def audit_csv(request: Request, run: str = Query("", max_length=80),
              limit: int = Query(100_000, ge=1, le=1_000_000)) -> Response:
    """The audit trail as CSV (for the quality system); the download is itself recorded."""
    store = get_store(request)
    text = audit_log.to_csv(audit_log.events(store, obj=run or None, limit=limit))
    audit(request, "download", run or "audit", "audit.csv")
    return Response(text.encode("utf-8"), media_type="text/csv; charset=utf-8",
                    headers={"content-disposition": 'attachment; filename="audit.csv"'})
