"""Background jobs: translations run in worker processes, the page polls them by id.

Why processes: a translation is CPU work in Python (parsing, compiling, simulating).
In a thread it would share the server's interpreter lock, so one slow or hostile
protocol could stop the server answering every other request.  Each job therefore
runs in its own child process (forked from a preloaded fork server, so starting one
costs milliseconds), and the server's thread only relays its progress.

Admission control: at most ``max_workers`` jobs run at once, at most ``max_queue``
wait, and one client (its address) may have at most ``per_client`` unfinished jobs;
beyond that :meth:`JobManager.submit` raises :class:`JobRefused` (HTTP 503 or 429).

A job reports progress as a list of events and can be cancelled.  Cancelling is
cooperative first (the work checks :meth:`JobContext.raise_if_cancelled` between
stages, so the run is saved as interrupted) and forced after ``cancel_grace_s``
(the worker is killed; the store then marks its run interrupted).  Every job is
also a row of the run store's ``jobs`` table, so a server restarted after a crash
shows the jobs it lost as interrupted instead of forgetting them.

``isolation="thread"`` runs work functions in threads of this process (for work
that cannot be pickled, e.g. tests' closures); the web app uses processes.
"""

from __future__ import annotations

import logging
import os
import threading
import time
import uuid
import weakref
from collections import OrderedDict
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from plateflow.errors import PlateflowError
from plateflow.web import job_rows
from plateflow.web.job_process import (
    JobCancelled,
    Status,
    Work,
    _child_main,
    _mp_context,
    _outcome,
)

FINISHED: tuple[Status, ...] = ("done", "failed", "cancelled", "interrupted")

KEEP_FINISHED = 50
"""Finished jobs kept in memory for polling; older ones are read back from the store."""

log = logging.getLogger("plateflow.web")


class JobRefused(Exception):
    """The job was not admitted: ``status`` is 429 (this client) or 503 (the server)."""

    def __init__(self, status: int, message: str, retry_after_s: int = 10) -> None:
        super().__init__(message)
        self.status = status
        self.retry_after_s = retry_after_s


@dataclass
class Job:
    id: str
    kind: str
    client: str = ""
    status: Status = "queued"
    events: list[dict] = field(default_factory=list)
    result: dict | None = None
    error: dict | None = None
    run_id: str | None = None
    created: float = field(default_factory=time.time)
    payload: dict | None = None  # the request, kept in the row so another process can start it
    finished: float | None = None
    cancel_requested: threading.Event = field(default_factory=threading.Event)

    def snapshot(self, since: int = 0) -> dict:
        """The job as JSON; ``since`` leaves out the first events (the page has them)."""
        return {
            "id": self.id, "kind": self.kind, "status": self.status,
            "events": self.events[since:], "event_count": len(self.events),
            "result": self.result, "error": self.error, "run_id": self.run_id,
            "created": self.created, "finished": self.finished,
            "cancel_requested": self.cancel_requested.is_set(),
        }


class JobContext:
    """What a work function sees of its job: progress reporting and the cancel flag."""

    def __init__(self, job: Job, lock: threading.Lock,
                 on_event: Callable[[Job], None] | None = None) -> None:
        self._job = job
        self._lock = lock
        self._on_event = on_event  # writes the job's row, for other server processes

    @property
    def job_id(self) -> str:
        return self._job.id

    def progress(self, event: dict) -> None:
        """Append one progress event (e.g. an attempt that finished)."""
        with self._lock:
            self._job.events.append(event)
        if self._on_event is not None:
            self._on_event(self._job)

    def run_started(self, run_id: str) -> None:
        """The run the job is writing (so the job row can point to it)."""
        with self._lock:
            self._job.run_id = run_id

    def cancelled(self) -> bool:
        return self._job.cancel_requested.is_set()

    def raise_if_cancelled(self) -> None:
        if self.cancelled():
            raise JobCancelled


class JobManager:
    """Runs work functions with admission control and keeps their state for polling."""

    def __init__(self, max_workers: int = 2, *, max_queue: int = 8, per_client: int = 2,
                 isolation: Literal["process", "thread"] = "thread",
                 store_path: str | Path | None = None, cancel_grace_s: float = 5.0,
                 max_job_s: float = 1800.0,
                 rebuild: Callable[[str, dict], Work] | None = None) -> None:
        """``rebuild(kind, payload)`` turns a job's stored request back into its work: with
        it, this manager also starts queued jobs other server processes gave up (their
        process stopped), see :mod:`plateflow.store.queue`."""
        self._pool = ThreadPoolExecutor(max_workers=max_workers, thread_name_prefix="plateflow-job")
        self._jobs: OrderedDict[str, Job] = OrderedDict()
        self._lock = threading.Lock()
        self.max_workers, self.max_queue, self.per_client = max_workers, max_queue, per_client
        self.isolation = isolation
        self.cancel_grace_s, self.max_job_s = cancel_grace_s, max_job_s
        self._store: Any = None
        if store_path is not None or isolation == "process":
            from plateflow.store import RunStore

            self._store = RunStore(store_path)  # opening it marks a dead server's jobs
        self._rebuild = rebuild
        self._closing = threading.Event()
        if rebuild is not None and self._store is not None:
            threading.Thread(target=job_rows.claim_loop,
                             args=(weakref.ref(self), self._closing), daemon=True,
                             name="plateflow-claim").start()

    # --- admission ------------------------------------------------------------------------

    def submit(self, kind: str, work: Work, client: str = "",
               payload: dict | None = None) -> dict:
        """Queue ``work``; raises :class:`JobRefused` when the queue or the client is full.

        ``payload`` (JSON) is the request ``rebuild`` makes the work from again."""
        job = Job(id=uuid.uuid4().hex[:12], kind=kind, client=client, payload=payload)
        with self._lock:
            unfinished = [j for j in self._jobs.values() if j.status not in FINISHED]
            mine = [j for j in unfinished if j.client == client]
            queued = [j for j in unfinished if j.status == "queued"]
            if len(mine) >= self.per_client:
                raise JobRefused(429, f"this client already has {len(mine)} translations "
                                      f"queued or running (at most {self.per_client}): wait "
                                      "for one to finish or cancel it")
            if len(unfinished) >= self.max_workers and len(queued) >= self.max_queue:
                raise JobRefused(503, f"the server is busy ({len(unfinished)} translations "
                                      f"queued or running): try again in a minute", 30)
            self._jobs[job.id] = job
            self._evict()
        self._persist(job)
        self._pool.submit(self._run, job, work)
        return job.snapshot()

    # --- running ----------------------------------------------------------------------------

    def _run(self, job: Job, work: Work) -> None:
        with self._lock:
            if job.status != "queued":
                return  # released to another server process at shutdown
            if job.cancel_requested.is_set():
                job.status, job.finished = "cancelled", time.time()
            else:
                job.status = "running"
        if job.status == "cancelled":
            self._persist(job)
            return
        self._persist(job)
        try:
            if self.isolation == "process":
                outcome = self._run_in_process(job, work)
            else:
                outcome = _outcome(work, JobContext(job, self._lock, self._persist), job.id)
        except Exception as exc:  # starting the worker failed (e.g. work not picklable)
            log.exception("job %s could not start", job.id)
            outcome = ("failed", None, {"kind": "InternalError", "message": (
                f"the translation could not start ({type(exc).__name__}); see the server log")})
        with self._lock:
            job.status, job.result, job.error = outcome
            job.finished = time.time()
        self._persist(job)

    def _run_in_process(self, job: Job, work: Work) -> tuple[Status, dict | None, dict | None]:
        context = _mp_context()
        receiver, sender = context.Pipe(duplex=False)
        cancel = context.Event()
        process = context.Process(target=_child_main, args=(work, job.id, sender, cancel,
                                                             dict(os.environ)),
                                  name=f"plateflow-job-{job.id}", daemon=True)
        process.start()
        sender.close()
        started = time.monotonic()
        cancel_sent: float | None = None
        outcome: tuple[Status, dict | None, dict | None] | None = None
        timed_out = False
        next_flag_check = time.monotonic() + job_rows.CANCEL_POLL_S
        try:
            while outcome is None:
                if cancel_sent is None and time.monotonic() >= next_flag_check:
                    next_flag_check = time.monotonic() + job_rows.CANCEL_POLL_S
                    if self._cancel_flagged(job.id):  # asked of another server process
                        job.cancel_requested.set()
                if job.cancel_requested.is_set() and cancel_sent is None:
                    cancel.set()
                    cancel_sent = time.monotonic()
                overdue = cancel_sent is not None and \
                    time.monotonic() - cancel_sent > self.cancel_grace_s
                timed_out = time.monotonic() - started > self.max_job_s
                if overdue or timed_out:
                    process.kill()  # cooperative cancel did not land: stop it for good
                    break
                try:
                    if not receiver.poll(0.1):
                        if not process.is_alive() and not receiver.poll(0):
                            break
                        continue
                    kind, payload = receiver.recv()
                except (EOFError, OSError):
                    break  # the worker ended without saying how
                if kind == "event":
                    with self._lock:
                        job.events.append(payload)
                    self._persist(job)  # another server process may be answering its polls
                elif kind == "run":
                    with self._lock:
                        job.run_id = payload
                    self._persist(job)
                else:
                    outcome = payload
        finally:
            receiver.close()
            process.join(timeout=10)
            if process.is_alive():
                process.kill()
                process.join(timeout=10)
            if self._store is not None and outcome is None:
                self._store.recover()  # the killed worker's run becomes "interrupted"
        if outcome is not None:
            return outcome
        if job.cancel_requested.is_set():
            return "cancelled", None, None
        if timed_out:
            return "failed", None, {"kind": "Timeout", "message": (
                f"the translation ran longer than {self.max_job_s:g} s and was stopped")}
        return "failed", None, {"kind": "InternalError", "message": (
            f"the worker process ended without a result (exit code {process.exitcode}); "
            "see the server log")}

    # --- state -------------------------------------------------------------------------------

    def _persist(self, job: Job) -> None:
        if self._store is not None:
            with self._lock:
                events = list(job.events)
            job_rows.persist(self._store, job, events)

    def _cancel_flagged(self, job_id: str) -> bool:
        return self._store is not None and job_rows.cancel_flagged(self._store, job_id)

    def is_local(self, job_id: str) -> bool:
        """Whether this process runs (or ran recently) the job, so it answers from memory."""
        with self._lock:
            return job_id in self._jobs

    def _evict(self) -> None:
        finished = [j for j in self._jobs.values() if j.status in FINISHED]
        for job in finished[: max(0, len(finished) - KEEP_FINISHED)]:
            del self._jobs[job.id]

    def get(self, job_id: str, since: int = 0) -> dict | None:
        """A job's snapshot: in memory while recent, else as the store recorded it."""
        with self._lock:
            job = self._jobs.get(job_id)
            if job is not None:
                return job.snapshot(since)
        if self._store is None:
            return None
        stored = self._store.get_job(job_id)
        if stored is None:
            return None
        return job_rows.snapshot(stored, since)  # another server process's job, or a lost one

    def cancel(self, job_id: str) -> dict | None:
        """Ask a job to stop; a queued job never starts, a running one stops at its next check."""
        with self._lock:
            job = self._jobs.get(job_id)
        if job is None:  # maybe another server process's: flag it in the shared row
            if self._store is None or self.get(job_id) is None:
                return None
            job_rows.request_cancel(self._store, job_id)
            return self.get(job_id)
        with self._lock:
            if job.status not in FINISHED:
                job.cancel_requested.set()
                if job.status == "queued":
                    job.status, job.finished = "cancelled", time.time()
            snapshot = job.snapshot()
        self._persist(job)
        return snapshot

    def wait(self, job_id: str, timeout: float = 30.0) -> dict | None:
        """Block until the job finished (for tests and the CLI); returns its snapshot."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            snapshot = self.get(job_id)
            if snapshot is None or snapshot["status"] in FINISHED:
                return snapshot
            time.sleep(0.02)
        return self.get(job_id)

    def has_capacity(self) -> bool:
        """Whether a worker is free (no job of this process waits for one)."""
        with self._lock:
            return sum(j.status not in FINISHED for j in self._jobs.values()) < self.max_workers

    def adopt(self, claimed: dict) -> None:
        """Run a job claimed from the store (another process admitted it)."""
        job = Job(id=claimed["id"], kind=claimed["kind"], client=claimed["client"],
                  created=job_rows.timestamp(claimed["created_at"]),
                  payload=claimed["payload"])
        with self._lock:
            self._jobs[job.id] = job
            self._evict()
        try:
            work = self._rebuild(job.kind, job.payload or {}) if self._rebuild else None
        except PlateflowError as exc:
            work, job.error = None, {"kind": type(exc).__name__, "message": str(exc)}
        if work is None:
            with self._lock:
                job.status, job.finished = "failed", time.time()
                job.error = job.error or {"kind": "InternalError",
                                          "message": "this server cannot start the job"}
            self._persist(job)
            return
        self._persist(job)
        self._pool.submit(self._run, job, work)

    def shutdown(self) -> None:
        """Stop: cancel every job; the ones that did not finish are recorded as interrupted,
        except queued ones with their request, which any other server process may start."""
        self._closing.set()
        with self._lock:
            unfinished = [j for j in self._jobs.values() if j.status not in FINISHED]
            handoff = [j for j in unfinished if j.status == "queued" and j.payload is not None
                       and self._store is not None]
            for job in handoff:
                job.status = "released"  # _run leaves it alone from now on
            for job in unfinished:
                if job not in handoff:
                    job.cancel_requested.set()
        self._pool.shutdown(wait=False, cancel_futures=True)
        released = {j.id for j in handoff if job_rows.release(self._store, j.id)}
        with self._lock:
            unfinished = [j for j in unfinished if j.id not in released]
            for job in unfinished:
                job.status, job.finished = "interrupted", time.time()
                job.error = {"kind": "Interrupted",
                             "message": "the server stopped before this job finished"}
        for job in unfinished:
            self._persist(job)
