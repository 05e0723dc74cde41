"""Jobs as rows of the run store, so that several server processes share them.

With ``uvicorn --workers N`` (or ``plateflow serve --processes N``) on a PostgreSQL
store, the request that polls a job may reach another process than the one running
it.  The running process therefore writes the job's status, events and result to
its row as they change, a poll that finds no job in memory answers from the row,
and a cancel asked of another process sets the row's flag, which the running
process reads every :data:`CANCEL_POLL_S`.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from datetime import datetime
from typing import Any

from plateflow.errors import PlateflowError

CLAIM_POLL_S = 2.0
"""How often a server process with a free worker looks for jobs other processes gave up."""
RECOVER_EVERY_S = 15.0
"""How often it also looks for server processes that died (every store open does too)."""
CANCEL_POLL_S = 1.0
"""How often a running job's row is read for a cancel asked of another server process."""

log = logging.getLogger("plateflow.web")


def _iso(stamp: float | None) -> str | None:
    return None if stamp is None else datetime.fromtimestamp(stamp).astimezone().isoformat()


def persist(store: Any, job: Any, events: list[dict]) -> None:
    """Write the job's row; a busy or broken store is logged, never fails the job."""
    try:
        store.save_job(job_id=job.id, kind=job.kind, status=job.status, client=job.client,
                       created_at=_iso(job.created) or "", finished_at=_iso(job.finished),
                       run_id=job.run_id, error=job.error, result=job.result, events=events,
                       # the request (up to the 1 MB text) once; later writes keep it
                       payload=job.payload if job.status == "queued" else None)
    except PlateflowError:
        log.exception("job %s: could not record its state", job.id)


def cancel_flagged(store: Any, job_id: str) -> bool:
    """Whether another process asked for the job to be cancelled."""
    try:
        stored = store.get_job(job_id)
    except PlateflowError:
        return False
    return bool(stored and stored["cancel_requested"])


def request_cancel(store: Any, job_id: str) -> None:
    try:
        store.request_cancel(job_id)
    except PlateflowError:
        log.exception("job %s: could not record the cancel request", job_id)


def snapshot(stored: dict, since: int = 0) -> dict:
    """The job API's snapshot of a stored row (same keys as ``Job.snapshot``)."""
    events = stored["events"]
    return {"id": stored["id"], "kind": stored["kind"], "status": stored["status"],
            "events": events[since:], "event_count": len(events),
            "result": stored["result"], "error": stored["error"], "run_id": stored["run_id"],
            "created": stored["created_at"], "finished": stored["finished_at"],
            "cancel_requested": stored["cancel_requested"]}


def timestamp(iso: str) -> float:
    """A stored ISO time as the job's ``created`` (seconds since the epoch)."""
    try:
        return datetime.fromisoformat(iso).timestamp()
    except ValueError:
        return time.time()


def release(store: Any, job_id: str) -> bool:
    """Hand a queued job over to the other server processes; False when that failed."""
    try:
        return bool(store.release_job(job_id))
    except PlateflowError:
        log.exception("job %s: could not release it", job_id)
        return False


def claim_loop(ref: Callable[[], Any], closing: threading.Event) -> None:
    """Background thread of a manager that can rebuild work: start released jobs, and now
    and then look for server processes that died (their queued jobs are released then).

    ``ref`` is a weak reference: the thread ends with its manager (an app never shut
    down, as in tests) instead of keeping it alive."""
    next_recovery = time.monotonic() + RECOVER_EVERY_S
    while not closing.wait(CLAIM_POLL_S):
        manager = ref()
        if manager is None:
            return
        if time.monotonic() >= next_recovery:
            next_recovery = time.monotonic() + RECOVER_EVERY_S
            try:
                manager._store.recover()
            except PlateflowError:
                log.warning("could not look for the jobs of stopped server processes")
        while manager.has_capacity() and not closing.is_set():
            try:
                claimed = manager._store.claim_job()
            except PlateflowError as exc:
                log.warning("could not look for released jobs: %s", exc)
                break
            if claimed is None:
                break
            log.info("job %s: started here, released by a stopped server process",
                     claimed["id"])
            manager.adopt(claimed)
        del manager
