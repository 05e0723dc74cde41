"""Who is running a run, and what happens to runs and web jobs whose process died.

A run is saved before its first attempt (``finished_at`` empty) and again when it
ends.  If its process is killed in between (kill -9, a crash, a power cut), the row
would read "running" for ever.  So each unfinished run gets an owner row (host, pid
and the process's start time, which tells a reused pid apart), and every time a
store is opened, unfinished runs whose owner is gone from this host are marked
``interrupted``.  Runs owned by another host are left alone: their owner cannot be
checked from here.

Web jobs (``jobs`` table) get the same treatment: a job that was queued or running
in a server process that is gone is ``interrupted`` and says so when polled.

These tables live beside the run tables (their own DDL, their own functions) so
that the run schema stays as it is.
"""

from __future__ import annotations

import json
import os
import socket
from functools import lru_cache
from typing import TYPE_CHECKING

from plateflow.loop.record import now_iso
from plateflow.store.compress import is_packed, pack, unpack

if TYPE_CHECKING:
    from plateflow.store.backend import Connection

INTERRUPTED = "interrupted"

DDL = """
CREATE TABLE IF NOT EXISTS run_owners (
    run_id  TEXT PRIMARY KEY REFERENCES runs (id) ON DELETE CASCADE,
    host    TEXT NOT NULL,
    pid     INTEGER NOT NULL,
    started TEXT NOT NULL DEFAULT ''
);
CREATE INDEX IF NOT EXISTS runs_unfinished ON runs (id) WHERE finished_at IS NULL;
CREATE TABLE IF NOT EXISTS jobs (
    id          TEXT PRIMARY KEY,
    kind        TEXT NOT NULL,
    status      TEXT NOT NULL,
    client      TEXT NOT NULL DEFAULT '',
    created_at  TEXT NOT NULL,
    finished_at TEXT,
    run_id      TEXT,
    error_json  TEXT,
    host        TEXT NOT NULL,
    pid         INTEGER NOT NULL,
    started     TEXT NOT NULL DEFAULT ''
);
CREATE INDEX IF NOT EXISTS jobs_open ON jobs (status) WHERE finished_at IS NULL;
"""


@lru_cache(maxsize=1)
def _host() -> str:
    return socket.gethostname()


def process_started(pid: int) -> str:
    """The process's start time in clock ticks since boot (Linux), or '' elsewhere."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as stat:
            fields = stat.read().rsplit(")", 1)[1].split()
        return fields[19]  # field 22 of stat(5), counted after the command name
    except (OSError, IndexError):
        return ""


def me() -> tuple[str, int, str]:
    """(host, pid, start time) of this process."""
    pid = os.getpid()
    return _host(), pid, process_started(pid)


def alive(host: str, pid: int, started: str) -> bool:
    """Whether the owner still runs; True for another host (it cannot be checked here)."""
    if host != _host():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass  # exists, owned by another user
    current = process_started(pid)
    return not (started and current and current != started)  # a reused pid is not the owner


def track_owner(db: Connection, run_id: str, finished: bool) -> None:
    """Record this process as the owner of an unfinished run; forget it once finished."""
    if finished:
        db.execute("DELETE FROM run_owners WHERE run_id = ?", (run_id,))
        return
    host, pid, started = me()
    db.execute("INSERT INTO run_owners (run_id, host, pid, started) VALUES (?, ?, ?, ?) "
               "ON CONFLICT(run_id) DO UPDATE SET host=excluded.host, pid=excluded.pid, "
               "started=excluded.started", (run_id, host, pid, started))


def mark_interrupted_runs(db: Connection) -> list[str]:
    """Mark unfinished runs whose owning process is gone as interrupted; their ids."""
    rows = db.execute(
        "SELECT r.id, o.host, o.pid, o.started FROM runs r LEFT JOIN run_owners o "
        "ON o.run_id = r.id WHERE r.finished_at IS NULL").fetchall()
    dead = [run_id for run_id, host, pid, started in rows
            if host is None or not alive(host, pid, started)]
    stamp = now_iso()
    message = ("interrupted: the process running it ended before the run finished "
               "(killed or crashed); translate the protocol again")
    marked = []
    for run_id in dead:
        # The record JSON is edited here, not with SQLite's json_set, so that the same
        # code runs on PostgreSQL; FOR UPDATE (PostgreSQL) keeps a concurrent recovery
        # or a late save of the same run from interleaving with this one.
        lock = " FOR UPDATE" if db.dialect == "postgresql" else ""
        row = db.execute("SELECT record_json FROM runs WHERE id = ? AND finished_at IS NULL"
                         + lock, (run_id,)).fetchone()
        if row is None:
            continue  # finished (or marked by another process) since the first look
        record = json.loads(unpack(row[0]))
        record.update(finished_at=stamp, outcome=INTERRUPTED)
        record["error"] = record.get("error") or message
        text = json.dumps(record)
        db.execute(
            "UPDATE runs SET finished_at = ?, outcome = ?, error = COALESCE(error, ?), "
            "record_json = ? WHERE id = ? AND finished_at IS NULL",
            (stamp, INTERRUPTED, message, _like(row[0], text), run_id))
        db.execute("DELETE FROM run_owners WHERE run_id = ?", (run_id,))
        marked.append(run_id)
    return marked


def _like(stored: str | bytes | memoryview, text: str) -> str | bytes:
    """``text`` stored the way ``stored`` was: packed as bytes, packed as text, or plain."""
    if not is_packed(stored):
        return text
    return pack(text, binary=not isinstance(stored, str))


# --- web jobs -------------------------------------------------------------------------------

def save_job(db: Connection, *, job_id: str, kind: str, status: str, client: str,
             created_at: str, finished_at: str | None, run_id: str | None,
             error: dict | None, result: dict | None = None,
             events: list[dict] | None = None, payload: dict | None = None) -> None:
    """Insert or update one web job's row (owned by this process).

    The result and events are kept too, so that any server process sharing the
    store answers a poll of the job (several ``uvicorn`` workers on PostgreSQL).
    """
    host, pid, started = me()
    db.execute(
        "INSERT INTO jobs (id, kind, status, client, created_at, finished_at, run_id, "
        "error_json, result_json, events_json, payload_json, host, pid, started) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) "
        "ON CONFLICT(id) DO UPDATE SET status=excluded.status, "
        "finished_at=excluded.finished_at, run_id=COALESCE(excluded.run_id, jobs.run_id), "
        "error_json=excluded.error_json, result_json=excluded.result_json, "
        "events_json=excluded.events_json, "
        "payload_json=COALESCE(excluded.payload_json, jobs.payload_json), "
        "host=excluded.host, pid=excluded.pid, started=excluded.started",
        (job_id, kind, status, client, created_at, finished_at, run_id,
         json.dumps(error) if error is not None else None,
         json.dumps(result) if result is not None else None,
         json.dumps(events or []), json.dumps(payload) if payload is not None else None,
         host, pid, started))


def load_job(db: Connection, job_id: str) -> dict | None:
    """A stored job as the job API shows it, or None."""
    row = db.execute("SELECT id, kind, status, created_at, finished_at, run_id, error_json, "
                     "result_json, events_json, cancel_requested FROM jobs WHERE id = ?",
                     (job_id,)).fetchone()
    if row is None:
        return None
    return {"id": row[0], "kind": row[1], "status": row[2], "created_at": row[3],
            "finished_at": row[4], "run_id": row[5],
            "error": json.loads(row[6]) if row[6] else None,
            "result": json.loads(row[7]) if row[7] else None,
            "events": json.loads(row[8]) if row[8] else [],
            "cancel_requested": bool(row[9])}


def request_cancel(db: Connection, job_id: str) -> bool:
    """Flag an unfinished job for cancelling (its server process polls the flag)."""
    cursor = db.execute("UPDATE jobs SET cancel_requested = 1 WHERE id = ? "
                        "AND finished_at IS NULL", (job_id,))
    return bool(cursor.rowcount)


def mark_interrupted_jobs(db: Connection) -> list[str]:
    """Queued or running jobs of a server process that is gone become interrupted.

    Each update names the owner it found dead, so two processes recovering at once
    (or a job another process just took over) never mark a live job.
    """
    rows = db.execute("SELECT id, host, pid, started FROM jobs WHERE finished_at IS NULL"
                      ).fetchall()
    dead = [(job_id, host, pid) for job_id, host, pid, started in rows
            if not alive(host, pid, started)]
    error = json.dumps({"kind": "Interrupted", "message": (
        "the server stopped before this job finished (restart or crash); start the "
        "translation again")})
    stamp = now_iso()
    marked = []
    for job_id, host, pid in dead:
        cursor = db.execute("UPDATE jobs SET status = ?, finished_at = ?, error_json = ? "
                            "WHERE id = ? AND finished_at IS NULL AND host = ? AND pid = ?",
                            (INTERRUPTED, stamp, error, job_id, host, pid))
        if cursor.rowcount:
            marked.append(job_id)
    return marked
