"""Sign-in endpoints of a shared server: the login page, login, logout, who am I.

The session cookie is HttpOnly and SameSite=Strict, and Secure when the request came
over TLS (``https``, as uvicorn reports it behind a proxy with ``--proxy-headers``) or
when the server was started with ``--cookie-secure``.  The CSRF cookie is readable by
the page's script (that is the point: auth.js copies it into a header) and is checked
against the session's own token on the server.
"""

from __future__ import annotations

import secrets
from datetime import timedelta

from fastapi import APIRouter, HTTPException, Request
from fastapi.responses import FileResponse, JSONResponse, Response
from pydantic import BaseModel, ConfigDict, Field

from plateflow.store import accounts
from plateflow.store import audit as audit_log
from plateflow.web.access import CSRF_COOKIE, SESSION_COOKIE
from plateflow.web.identity import account, accounts_on, audit, get_store

router = APIRouter(tags=["accounts"])

MAX_FAILED_LOGINS = 10
LOCKOUT_MINUTES = 15
"""After this many failed sign-ins as one name within the window, that name is refused
(HTTP 429) until the window has passed: a password cannot be guessed at line speed."""


def _static(name: str) -> FileResponse:
    from plateflow.web.app import STATIC_DIR

    return FileResponse(STATIC_DIR / name, headers={"cache-control": "no-cache"})


def cookie_secure(request: Request) -> bool:
    """Whether cookies get the Secure flag: configured, else when the request was https."""
    configured = getattr(request.app.state.settings, "cookie_secure", None)
    return bool(configured) if configured is not None else request.url.scheme == "https"


def _set_cookie(response: Response, request: Request, name: str, value: str, *,
                http_only: bool, max_age: int | None = None) -> None:
    response.set_cookie(name, value, max_age=max_age, path="/", httponly=http_only,
                        samesite="strict", secure=cookie_secure(request))


def _no_accounts() -> HTTPException:
    return HTTPException(404, "this server has no accounts (single-user mode on loopback): "
                              "nothing to sign in to")


@router.api_route("/login", methods=["GET", "HEAD"], include_in_schema=False)
def login_page(request: Request) -> Response:
    """The sign-in page; it sets the pre-session CSRF cookie the login request echoes."""
    if not accounts_on(request):
        return Response(status_code=303, headers={"location": "/"})
    response = _static("login.html")
    if not request.cookies.get(CSRF_COOKIE):
        _set_cookie(response, request, CSRF_COOKIE, secrets.token_urlsafe(32), http_only=False)
    return response


@router.api_route("/audit", methods=["GET", "HEAD"], include_in_schema=False)
def audit_page() -> FileResponse:
    """The audit trail view (reviewers and admins)."""
    return _static("audit.html")


@router.api_route("/admin", methods=["GET", "HEAD"], include_in_schema=False)
def admin_page() -> FileResponse:
    """The accounts view (admins): users, API tokens, the self-approval setting."""
    return _static("admin.html")


class LoginRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = Field(min_length=1, max_length=64)
    password: str = Field(min_length=1, max_length=1000)


@router.post("/api/login")
def login(body: LoginRequest, request: Request) -> Response:
    """Check name and password; on success start a session (cookie) and say who it is."""
    if not accounts_on(request):
        raise _no_accounts()
    store = get_store(request)
    name = body.name[:64]
    window_start = accounts.iso(accounts.now() - timedelta(minutes=LOCKOUT_MINUTES))
    if audit_log.failed_logins(store, name, window_start) >= MAX_FAILED_LOGINS:
        # Counted in the store, so every server process sees the same count.
        raise HTTPException(429, f"too many failed sign-ins as {name}: wait "
                                 f"{LOCKOUT_MINUTES} minutes or ask an admin",
                            headers={"retry-after": str(LOCKOUT_MINUTES * 60)})
    user = accounts.check_password(store, body.name, body.password)
    if user is None:
        audit(request, "login_failed", body.name[:64], "wrong name or password",
              who=body.name[:64])
        raise HTTPException(401, "wrong name or password (an admin can reset an account)")
    session_id, csrf = accounts.start_session(store, user.name)
    audit(request, "login", user.name, f"role {user.role}", who=user.name)
    response = JSONResponse({"name": user.name, "role": user.role})
    max_age = accounts.SESSION_HOURS * 3600
    _set_cookie(response, request, SESSION_COOKIE, session_id, http_only=True, max_age=max_age)
    _set_cookie(response, request, CSRF_COOKIE, csrf, http_only=False, max_age=max_age)
    return response


@router.post("/api/logout")
def logout(request: Request) -> Response:
    """End this session (the cookie stops working at once, not only in this browser)."""
    if not accounts_on(request):
        raise _no_accounts()
    session_id = request.cookies.get(SESSION_COOKIE)
    if session_id:
        accounts.end_session(get_store(request), session_id)
    audit(request, "logout", request.state.account.name)
    response = JSONResponse({"signed_out": True})
    response.delete_cookie(SESSION_COOKIE, path="/", samesite="strict",
                           secure=cookie_secure(request), httponly=True)
    return response


@router.get("/api/me")
def me(request: Request) -> dict:
    """Who is signed in (``accounts: false`` on a single-user server, where nobody must)."""
    if not accounts_on(request):
        return {"accounts": False, "name": None, "role": None}
    user = account(request)
    return {"accounts": True, "name": user.name if user else None,
            "role": user.role if user else None}
