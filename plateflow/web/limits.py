"""Request size limit, same-origin check, error catching and security headers (ASGI).

The size limit is enforced twice: a declared ``Content-Length`` above the limit is
refused before anything is read, and a streamed body (no or a lying length) is
read here, counted while it arrives, and refused with 413 the moment it passes the
limit, before the application sees any of it (so the answer is 413, not the
framework's 400 for a body it could not read), and no request makes the server
buffer more than ``max_bytes``.

Requests that change state (POST, PUT, PATCH, DELETE) must come from the page
itself: a browser marks a request from another site with ``Sec-Fetch-Site`` and an
``Origin`` naming that site, and :class:`SameOrigin` refuses those with 403 (a
script or curl sends neither and is let through: it is not a victim's browser).

:class:`CatchErrors` turns a bug into a short JSON 500 itself, so the server keeps
the connection open (a 500 that escapes to the server closes it).

The headers make the page refuse anything but its own assets: even if some
user text were ever inserted as markup, the Content-Security-Policy forbids
inline and foreign scripts, so a protocol containing ``<script>`` cannot run.
"""

from __future__ import annotations

import json
from collections.abc import Awaitable, Callable, MutableMapping
from typing import Any

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

MAX_BODY_BYTES = 2_000_000
"""Largest request body: a 1 MB protocol text plus a 1536-well layout fit well inside."""

CONTENT_SECURITY_POLICY = (
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'; "
    "frame-ancestors 'none'"
)

SECURITY_HEADERS = [
    (b"content-security-policy", CONTENT_SECURITY_POLICY.encode()),
    (b"x-content-type-options", b"nosniff"),
    (b"referrer-policy", b"no-referrer"),
    (b"x-frame-options", b"DENY"),
]


def _error_body(limit: int) -> bytes:
    message = (
        f"the request is larger than {limit / 1e6:.1f} MB: paste the protocol section only "
        "(a kit manual's procedure is a few kB)"
    )
    return json.dumps({"error": {"kind": "InputError", "message": message}}).encode()


class BodySizeLimit:
    """Refuse request bodies above ``max_bytes`` with HTTP 413 and a JSON error."""

    def __init__(self, app: ASGIApp, max_bytes: int = MAX_BODY_BYTES) -> None:
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None:
            try:
                too_big = int(declared) > self.max_bytes
            except ValueError:
                too_big = False  # the server rejects a malformed length itself
            if too_big:
                await self._refuse(send)
                return
        # Read the whole body first (at most max_bytes), then hand it on in one piece.
        chunks: list[bytes] = []
        received = 0
        while True:
            message = await receive()
            if message["type"] != "http.request":  # the client went away
                await self.app(scope, _replay([message], receive), send)
                return
            body = message.get("body", b"")
            received += len(body)
            if received > self.max_bytes:
                await self._refuse(send)
                return
            chunks.append(body)
            if not message.get("more_body"):
                break
        whole = {"type": "http.request", "body": b"".join(chunks), "more_body": False}
        await self.app(scope, _replay([whole], receive), send)

    async def _refuse(self, send: Send) -> None:
        body = _error_body(self.max_bytes)
        await send({
            "type": "http.response.start", "status": 413,
            "headers": [(b"content-type", b"application/json"),
                        (b"content-length", str(len(body)).encode()), *SECURITY_HEADERS],
        })
        await send({"type": "http.response.body", "body": body})


def _replay(messages: list[Message], receive: Receive) -> Receive:
    """A receive that first hands out ``messages``, then defers to the real one."""
    pending = list(messages)

    async def replayed() -> Message:
        if pending:
            return pending.pop(0)
        return await receive()

    return replayed


async def _send_json(send: Send, status: int, kind: str, message: str) -> None:
    body = json.dumps({"error": {"kind": kind, "message": message}}).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"),
                            (b"content-length", str(len(body)).encode())]})
    await send({"type": "http.response.body", "body": body})


UNSAFE_METHODS = frozenset({"POST", "PUT", "PATCH", "DELETE"})
CROSS_SITE_REFUSAL = ("this request came from another web site: the plateflow page must be "
                      "used from its own address (open it there and try again)")


def cross_site(headers: dict[bytes, bytes]) -> bool:
    """Whether a browser says the request comes from a page of another origin."""
    fetch_site = headers.get(b"sec-fetch-site", b"").decode("latin-1").lower()
    if fetch_site and fetch_site not in ("same-origin", "none"):
        return True
    origin = headers.get(b"origin")
    if origin is None:
        return False
    from urllib.parse import urlsplit

    origin_host = urlsplit(origin.decode("latin-1")).netloc.lower()
    host = headers.get(b"host", b"").decode("latin-1").lower()
    return not origin_host or origin_host != host  # "null" origins are refused too


class SameOrigin:
    """Refuse state-changing requests a browser sent from another site (HTTP 403)."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http" and scope.get("method", "GET").upper() in UNSAFE_METHODS \
                and cross_site(dict(scope.get("headers") or [])):
            await _send_json(send, 403, "Forbidden", CROSS_SITE_REFUSAL)
            return
        await self.app(scope, receive, send)


class CatchErrors:
    """Answer an unexpected exception with a JSON 500 here, keeping the connection open."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = False

        async def tracking_send(message: Message) -> None:
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, receive, tracking_send)
        except Exception as exc:
            import logging

            logging.getLogger("plateflow.web").exception("unhandled error")
            if started:  # half a response went out: only closing can end it
                raise
            await _send_json(send, 500, "InternalError",
                             f"internal error ({type(exc).__name__}); see the server log")


class SecurityHeaders:
    """Add the security headers above to every HTTP response."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return

        async def with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                names = {name.lower() for name, _ in message.get("headers", [])}
                extra = [(k, v) for k, v in SECURITY_HEADERS if k not in names]
                message["headers"] = [*message.get("headers", []), *extra]
            await send(message)

        await self.app(scope, receive, with_headers)
