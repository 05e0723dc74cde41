"""Access control of a shared server: login, roles and CSRF for every route (ASGI).

Each route of the app has a line in :data:`ACCESS` naming the least role that may use
it (``public`` for the login page and the static assets).  The check runs before the
route, in :class:`AccessControl`, on the template of :data:`ACCESS` the path fits, so it
fails closed: a path without a line is answered 404 to everyone (and a test lists the
app's routes with :func:`app_routes` so that a new endpoint cannot ship without one).

A request is authenticated by the session cookie (set by ``POST /api/login``) or by an
API token (``Authorization: Bearer pf_...``).  A state-changing request made with the
cookie must also carry the session's CSRF token in the ``X-CSRF-Token`` header (the
page's auth.js adds it; a token request needs none: a browser never sends one by
itself).  The login request has no session yet: it is checked by double submit, the
``pf_csrf`` cookie set by the login page against the same header.

With accounts off (loopback single-user mode) nothing here is checked.
"""

from __future__ import annotations

import hmac
import json
import re
from typing import Any

from starlette.requests import Request
from starlette.routing import Mount, compile_path

from plateflow.store import accounts
from plateflow.web.identity import get_store
from plateflow.web.limits import SECURITY_HEADERS, UNSAFE_METHODS, Receive, Scope, Send

SESSION_COOKIE = "pf_session"
CSRF_COOKIE = "pf_csrf"
CSRF_HEADER = "x-csrf-token"

ACCESS: dict[str, str] = {
    # pages and assets
    "GET /": "author", "GET /login": "public", "GET /audit": "reviewer", "GET /admin": "admin",
    "GET /static": "public", "GET /api/openapi.json": "author",
    # accounts
    "POST /api/login": "public", "POST /api/logout": "author", "GET /api/me": "public",
    "GET /api/admin/users": "admin", "POST /api/admin/users": "admin",
    "POST /api/admin/users/{name}/token": "admin",
    "GET /api/admin/settings": "admin", "POST /api/admin/settings": "admin",
    # translation (author: translate, edit, save)
    "GET /api/options": "author", "POST /api/translate": "author",
    "GET /api/jobs/{job_id}": "author", "GET /api/jobs/{job_id}/wait": "author",
    "POST /api/jobs/{job_id}/cancel": "author",
    "POST /api/layout/empty": "author", "POST /api/layout/assign": "author",
    "POST /api/layout/preset": "author", "POST /api/layout/view": "author",
    "POST /api/layout/import": "author", "POST /api/layout/export": "author",
    "POST /api/layout/group": "author",
    "GET /api/runs/{run_id}/timeline": "author",
    # templates (each account's own) and the bundled examples
    "GET /api/templates": "author", "POST /api/templates": "author",
    "GET /api/templates/{template_id}": "author", "DELETE /api/templates/{template_id}": "author",
    "GET /api/examples": "author", "GET /api/examples/{name}": "author",
    # runs: reading is for every account, signing for reviewers
    "GET /api/runs": "author", "GET /api/runs/{run_id}": "author",
    "GET /api/runs/{run_id}/download/{name}": "author",
    "GET /api/runs/{run_id}/wells/{well}": "author",
    "POST /api/runs/{run_id}/approve": "reviewer", "POST /api/runs/{run_id}/reject": "reviewer",
    "POST /api/runs/{run_id}/revoke": "reviewer",
    # the audit trail
    "GET /api/audit": "reviewer", "GET /api/audit.csv": "reviewer",
}
"""``"METHOD /route/template"`` -> the least role (``public``: no login); HEAD is GET."""

PAGES = frozenset({"/", "/audit", "/admin"})
"""Routes a browser navigates to: an anonymous visit is sent to the login page."""


PUBLIC_PREFIXES = ("/static/",)
"""Mounted folders anyone may read (the page's scripts, styles and pictures)."""


def rule_key(method: str, template: str) -> str:
    return f"{'GET' if method == 'HEAD' else method} {template}"


def _compile() -> list[tuple[str, re.Pattern[str]]]:
    templates = sorted({key.split(" ", 1)[1] for key in ACCESS} - {"/static"})
    return [(t, compile_path(t)[0]) for t in templates]


TEMPLATES = _compile()


def template_of(path: str) -> str | None:
    """The route template of :data:`ACCESS` that ``path`` fits (None: none fits)."""
    if path.startswith(PUBLIC_PREFIXES):
        return "/static"
    for template, pattern in TEMPLATES:
        if pattern.match(path):
            return template
    return None


def app_routes(app: Any) -> list[tuple[str, str]]:
    """Every (method, template) the app serves, routers included (for the tests and docs).

    FastAPI >= 0.16x keeps included routers as nodes of their own; older ones flatten them.
    """
    found: list[tuple[str, str]] = []

    def walk(routes: Any) -> None:
        for route in routes:
            if hasattr(route, "effective_candidates"):  # an included router
                walk(route.effective_candidates())
                continue
            original = getattr(route, "original_route", route)
            path = getattr(route, "path", "") or getattr(original, "path", "")
            if isinstance(original, Mount):
                found.append(("GET", path))
                continue
            for method in sorted(getattr(original, "methods", None) or ()):
                found.append((method, path))

    walk(app.router.routes)
    return found


async def _answer(send: Send, status: int, message: str, *, kind: str = "Forbidden",
                  headers: list[tuple[bytes, bytes]] | None = None) -> None:
    body = json.dumps({"error": {"kind": kind, "message": message}}).encode()
    await send({"type": "http.response.start", "status": status, "headers": [
        (b"content-type", b"application/json"), (b"content-length", str(len(body)).encode()),
        (b"cache-control", b"no-store"), *SECURITY_HEADERS, *(headers or [])]})
    await send({"type": "http.response.body", "body": body})


async def _redirect(send: Send, location: str) -> None:
    await send({"type": "http.response.start", "status": 303, "headers": [
        (b"location", location.encode()), (b"content-length", b"0"), *SECURITY_HEADERS]})
    await send({"type": "http.response.body", "body": b""})


def identify(store: Any, request: Request) -> tuple[accounts.User | None, str | None]:
    """The account of the request and its session's CSRF token (None for an API token)."""
    header = request.headers.get("authorization", "")
    if header[:7].lower() == "bearer ":
        return accounts.token_user(store, header[7:].strip()), None
    session_id = request.cookies.get(SESSION_COOKIE)
    if not session_id:
        return None, None
    found = accounts.session_user(store, session_id)
    return found if found is not None else (None, None)


def _same(a: str | None, b: str | None) -> bool:
    return bool(a) and bool(b) and hmac.compare_digest(str(a), str(b))


class AccessControl:
    """Refuse what the request's account may not do (401 anonymous, 403 role or CSRF)."""

    def __init__(self, app: Any) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        application = scope["app"]
        state = scope.setdefault("state", {})
        state["account"] = None
        if not getattr(application.state.settings, "accounts", False):
            await self.app(scope, receive, send)
            return
        method = scope.get("method", "GET").upper()
        template = template_of(scope.get("path", ""))
        rule = ACCESS.get(rule_key(method, template)) if template else None
        request = Request(scope)
        unsafe = method in UNSAFE_METHODS
        # Static assets are for everyone: no store lookup for each script and picture.
        user, csrf = (None, None) if template == "/static" else identify(get_store(request),
                                                                         request)
        if rule == "public":
            state["account"] = user  # /api/me tells the page who is signed in
            if unsafe and not _same(request.headers.get(CSRF_HEADER),
                                    request.cookies.get(CSRF_COOKIE)):
                await _answer(send, 403, "the login form's CSRF token is missing or wrong: "
                              "reload the login page and sign in again")
                return
            await self.app(scope, receive, send)
            return
        if user is None:
            if method in ("GET", "HEAD") and template in PAGES:
                await _redirect(send, "/login")
                return
            await _answer(send, 401, "sign in first: this server has accounts (open /login, "
                          "or send an API token as 'Authorization: Bearer ...')",
                          kind="Unauthorized")
            return
        if unsafe and csrf is not None and not _same(request.headers.get(CSRF_HEADER), csrf):
            await _answer(send, 403, "the request's CSRF token is missing or wrong: reload the "
                          "page (a script should use an API token)")
            return
        if template is None:  # fail closed: a route without a rule is no route
            await _answer(send, 404, f"no endpoint {method} {scope.get('path', '')}",
                          kind="NotFound")
            return
        if rule is not None and not user.may(rule):
            await _answer(send, 403, f"{method} {template} needs the {rule} role; "
                          f"{user.name} is {user.role} (an admin can change it)")
            return
        state["account"] = user
        state["csrf"] = csrf
        await self.app(scope, receive, send)
