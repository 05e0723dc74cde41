"""What runs inside a job's worker process, and the fork server the workers come from.

See :mod:`plateflow.web.jobs` for why jobs run in processes; this module is the child
side: the context a work function sees there (events go to the server by pipe), the
entry point, and how one outcome is told from another.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
from collections.abc import Callable
from functools import lru_cache
from typing import Any, Literal

from plateflow.errors import PlateflowError

Status = Literal["queued", "running", "done", "failed", "cancelled", "interrupted", "released"]
"""``released``: a queued job given to another server process when this one stopped."""
Work = Callable[[Any], dict]

log = logging.getLogger("plateflow.web")

__all__ = ["JobCancelled", "Status", "Work"]


class JobCancelled(Exception):
    """Raised inside a job's work function when the user cancelled it."""


class _ChildContext:
    """:class:`JobContext` inside a worker process: events go to the server by pipe."""

    def __init__(self, job_id: str, conn: Any, cancel: Any) -> None:
        self._job_id, self._conn, self._cancel = job_id, conn, cancel

    @property
    def job_id(self) -> str:
        return self._job_id

    def progress(self, event: dict) -> None:
        self._conn.send(("event", event))

    def run_started(self, run_id: str) -> None:
        self._conn.send(("run", run_id))

    def cancelled(self) -> bool:
        return bool(self._cancel.is_set())

    def raise_if_cancelled(self) -> None:
        if self.cancelled():
            raise JobCancelled



def _outcome(work: Work, context: Any, job_id: str) -> tuple[Status, dict | None, dict | None]:
    """Run ``work`` and turn what happened into (status, result, error)."""
    try:
        result = work(context)
    except JobCancelled:
        return "cancelled", None, None
    except PlateflowError as exc:
        from plateflow.web.error_handlers import error_payload

        return "failed", None, error_payload(exc)["error"]
    except Exception as exc:  # a bug: keep the server alive, report it short
        log.exception("job %s failed", job_id)
        return "failed", None, {"kind": "InternalError",
                                "message": f"internal error ({type(exc).__name__}); "
                                           "see the server log"}
    return "done", result, None


def _child_main(work: Work, job_id: str, conn: Any, cancel: Any,
                environ: dict[str, str]) -> None:
    """Entry point of a worker process: run the work, send its outcome, exit.

    The fork server was started once, with the environment of that moment; the job
    gets the server's environment of now (keys, base URLs), as a thread would.
    """
    os.environ.clear()
    os.environ.update(environ)
    status, result, error = _outcome(work, _ChildContext(job_id, conn, cancel), job_id)
    try:
        conn.send(("end", (status, result, error)))
    finally:
        conn.close()


@lru_cache(maxsize=1)
def _mp_context() -> Any:
    """A fork server with the pipeline preloaded (spawn where there is no fork server)."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["plateflow.web.pipeline", "plateflow.loop"])
    return context


