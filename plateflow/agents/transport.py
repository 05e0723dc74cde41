"""The HTTP client the SDK providers use: per-try deadlines and a fast reachability probe.

httpx's read timeout bounds each wait for bytes, not a whole response: a server that
trickles one byte every few seconds would hold a call for ever.
:class:`DeadlineTransport` gives every request a total deadline (its connect plus read
timeout, which :class:`~plateflow.agents.retry.CallBudget` has already cut to the
time the call has left) and aborts the body as a read timeout once it passes.

:func:`check_reachable` opens (and closes) one TCP connection to a model server
before a run starts, with the connect timeout, so that a server that is not running
is reported in a few seconds, with its URL, before anything is stored.
"""

from __future__ import annotations

import socket
import time
from collections.abc import Iterator
from typing import Any
from urllib.parse import urlsplit

from plateflow.errors import ProviderError

START_SERVER_HINT = (
    "start the model server first (e.g. 'llama-server -m model.gguf --port 8080' or "
    "'vllm serve MODEL'), or check the URL in the model spec"
)


class ServerUnreachable(ProviderError):
    """No TCP connection to the model server: a setup problem, not a translation outcome.

    Raised before the run is created, so nothing is stored; the CLI exits with the
    usage/environment code (2).
    """

    exit_code = 2


def check_reachable(base_url: str, connect_timeout_s: float, what: str = "") -> None:
    """Raise :class:`ServerUnreachable` when nothing accepts a connection at ``base_url``."""
    parts = urlsplit(base_url)
    host = parts.hostname
    if not host:
        return  # the SDK reports a malformed URL itself
    port = parts.port or (443 if parts.scheme == "https" else 80)
    started = time.monotonic()
    try:
        with socket.create_connection((host, port), timeout=connect_timeout_s):
            return
    except OSError as exc:
        waited = time.monotonic() - started
        reason = "timed out" if isinstance(exc, TimeoutError) or "timed out" in str(exc) \
            else (exc.strerror or str(exc))
        label = f"{what}: " if what else ""
        raise ServerUnreachable(
            f"{label}cannot reach the model server at {base_url} ({reason} after "
            f"{waited:.1f} s): {START_SERVER_HINT}"
        ) from None


def deadline_transport(httpx_module: Any) -> Any:
    """A transport for ``httpx_module`` (the HTTP library the SDKs use) with deadlines."""

    class DeadlineStream(httpx_module.SyncByteStream):
        """A response body that raises a read timeout once the request's deadline passed."""

        def __init__(self, inner: Any, deadline: float, request: Any) -> None:
            self._inner, self._deadline, self._request = inner, deadline, request

        def __iter__(self) -> Iterator[bytes]:
            for chunk in self._inner:
                if time.monotonic() > self._deadline:
                    raise httpx_module.ReadTimeout(
                        "the response took longer than the call's time budget",
                        request=self._request)
                yield chunk

        def close(self) -> None:
            close = getattr(self._inner, "close", None)
            if callable(close):
                close()

    class DeadlineTransport(httpx_module.BaseTransport):
        def __init__(self) -> None:
            self._inner = httpx_module.HTTPTransport()

        def handle_request(self, request: Any) -> Any:
            timeout = request.extensions.get("timeout") or {}
            total = (timeout.get("connect") or 0.0) + (timeout.get("read") or 0.0)
            deadline = time.monotonic() + total
            response = self._inner.handle_request(request)
            if not total:
                return response
            stream = DeadlineStream(response.stream, deadline, request)
            return httpx_module.Response(response.status_code, headers=response.headers,
                                         stream=stream, extensions=response.extensions,
                                         request=request)

        def close(self) -> None:
            self._inner.close()

    return DeadlineTransport()


def sdk_http_client(default_client_cls: type) -> tuple[Any, Any]:
    """(an SDK's default HTTP client with the deadline transport, its httpx module).

    ``default_client_cls`` is the SDK's ``DefaultHttpxClient``; its HTTP library
    (``httpx`` or ``httpx2``, depending on the SDK version) is found from its bases, so
    the transport and the timeouts are built with the same library the SDK uses.
    """
    import importlib

    base = next(c for c in default_client_cls.__mro__[1:] if c.__name__ == "Client")
    module = importlib.import_module(base.__module__.split(".")[0])
    return default_client_cls(transport=deadline_transport(module)), module


def endpoint_of(client: Any) -> str:
    """The base URL an SDK client really sends to (its env variables included)."""
    return str(getattr(client, "base_url", "") or "").rstrip("/")
