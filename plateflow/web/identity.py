"""Who is asking: the run store of the app, the request's account, and audit events.

:class:`plateflow.web.access.AccessControl` puts the logged-in account (or None in
loopback single-user mode) on ``request.state.account`` before any endpoint runs;
endpoints read it through :func:`account` and record what they did with :func:`audit`.
"""

from __future__ import annotations

import logging
from typing import Any

from fastapi import Request

from plateflow.errors import PlateflowError
from plateflow.store import RunStore
from plateflow.store import audit as audit_log
from plateflow.store.accounts import User

LOCAL_ACTOR = "local"
"""The actor of events in loopback single-user mode (no accounts)."""

log = logging.getLogger("plateflow.web")


def get_store(request: Request) -> RunStore:
    """The app's run store, opened once (it opens a short connection per operation)."""
    state = request.app.state
    if getattr(state, "store", None) is None:
        state.store = RunStore(state.settings.store_path)
    return state.store


def accounts_on(request: Request) -> bool:
    """Whether this server has accounts (a shared server) or is single-user (loopback)."""
    return bool(getattr(request.app.state.settings, "accounts", False))


def account(request: Request) -> User | None:
    """The logged-in account of this request (None: single-user mode or anonymous)."""
    return getattr(request.state, "account", None)


def actor(request: Request) -> str:
    """The name audit events carry: the account, or ``local`` on a single-user server."""
    user = account(request)
    return user.name if user is not None else LOCAL_ACTOR


def client_of(request: Request) -> str:
    return request.client.host if request.client else ""


def audit(request: Request, kind: str, obj: str = "", detail: str = "",
          who: str | None = None) -> None:
    """Append an audit event for this request; a store that cannot be written is logged
    and raised (an action the trail cannot record must not look done)."""
    try:
        audit_log.record(get_store(request), kind, who or actor(request), obj, detail,
                         client_of(request))
    except PlateflowError:
        log.exception("could not record the audit event %s %s", kind, obj)
        raise


class _AuthorWatch:
    """A job context that also records who started the run, when the run gets its id."""

    def __init__(self, context: Any, kind: str, actor: str, client: str, store_path: Any,
                 detail: str) -> None:
        self._context, self._kind, self._actor = context, kind, actor
        self._client, self._store_path, self._detail = client, store_path, detail

    def run_started(self, run_id: str) -> None:
        audit_log.record(RunStore(self._store_path), self._kind, self._actor, run_id,
                         self._detail, self._client)
        self._context.run_started(run_id)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._context, name)


def authored_work(context: Any, *, work: Any, actor_name: str, client: str, store_path: Any,
                  **kwargs: Any) -> dict:
    """Run a translation job's ``work`` and record its translate (or edit) event with the
    account that asked for it: the run's author, whom :mod:`plateflow.web.signoff` checks.

    Module level (and so picklable): it runs in the job's worker process.
    """
    edited_from = kwargs.get("edited_from") or ""
    watch = _AuthorWatch(context, "edit" if edited_from else "translate", actor_name, client,
                         store_path, f"edited from {edited_from}" if edited_from else
                         f"parser {kwargs.get('parser', '')}")
    return work(watch, store_path=store_path, **kwargs)
