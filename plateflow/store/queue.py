"""Queued web jobs that outlive their server process: released, then claimed by another.

A job that was still *queued* (not started) when its server process stopped or died
loses nothing by running elsewhere: its request is in its row (``payload_json``).
Such a job is *released* (owner cleared: ``pid = 0``, ``host = ''``) instead of being
marked interrupted, and any server process sharing the store *claims* it when it has
a free worker: one atomic statement, ``UPDATE ... WHERE id = (SELECT ... FOR UPDATE
SKIP LOCKED)`` on PostgreSQL (two processes never claim the same job and never wait
on each other), the same under SQLite's write lock there.  A job that was already
*running* is not re-run (its run is partly stored): it becomes interrupted as before.
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

from plateflow.store import liveness

if TYPE_CHECKING:
    from plateflow.store.backend import Connection

UNOWNED_PID = 0


def release(db: Connection, job_id: str) -> bool:
    """Give up a queued job so another process may claim it; False if it is not queued
    (started, finished) or has no payload to start it from."""
    cursor = db.execute(
        "UPDATE jobs SET host = '', pid = ?, started = '' WHERE id = ? AND status = 'queued' "
        "AND finished_at IS NULL AND payload_json IS NOT NULL", (UNOWNED_PID, job_id))
    return bool(cursor.rowcount)


def release_dead(db: Connection) -> list[str]:
    """Queued jobs (with a payload) of server processes that are gone: released."""
    rows = db.execute("SELECT id, host, pid, started FROM jobs WHERE finished_at IS NULL "
                      "AND status = 'queued' AND payload_json IS NOT NULL AND pid <> ?",
                      (UNOWNED_PID,)).fetchall()
    freed = []
    for job_id, host, pid, started in rows:
        if liveness.alive(host, pid, started):
            continue
        cursor = db.execute("UPDATE jobs SET host = '', pid = ?, started = '' WHERE id = ? "
                            "AND host = ? AND pid = ? AND status = 'queued'",
                            (UNOWNED_PID, job_id, host, pid))
        if cursor.rowcount:
            freed.append(job_id)
    return freed


def claim(db: Connection) -> dict | None:
    """Take the oldest released job for this process; None when there is none."""
    host, pid, started = liveness.me()
    skip = " FOR UPDATE SKIP LOCKED" if db.dialect == "postgresql" else ""
    row = db.execute(
        "UPDATE jobs SET host = ?, pid = ?, started = ? WHERE id = (SELECT id FROM jobs "
        "WHERE pid = ? AND status = 'queued' AND finished_at IS NULL "
        f"AND payload_json IS NOT NULL ORDER BY created_at, id LIMIT 1{skip}) "
        "AND pid = ? RETURNING id, kind, client, created_at, payload_json",
        (host, pid, started, UNOWNED_PID, UNOWNED_PID)).fetchone()
    if row is None:
        return None
    return {"id": row[0], "kind": row[1], "client": row[2], "created_at": row[3],
            "payload": json.loads(row[4])}
