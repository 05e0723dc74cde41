"""The run store after a kill: unfinished runs and web jobs of a dead process are marked
interrupted when the store opens; run-id prefixes are literal (issue 12 points 5-6)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from test_store import make_record, save

from plateflow.errors import InputError
from plateflow.store import RunStore
from plateflow.store.liveness import INTERRUPTED, load_job, save_job

REPO = Path(__file__).resolve().parents[2]


def _run_and_get_killed(code: str, store_path: Path) -> None:
    """Run ``code`` in a fresh interpreter that SIGKILLs itself when done."""
    script = textwrap.dedent(code) + "\nimport os, signal\nos.kill(os.getpid(), signal.SIGKILL)\n"
    result = subprocess.run([sys.executable, "-c", script, str(store_path)], cwd=REPO,
                            env={**os.environ, "PYTHONPATH": str(REPO)}, timeout=60,
                            capture_output=True, text=True)
    assert result.returncode == -signal.SIGKILL, result.stderr


def test_a_run_of_a_killed_process_is_interrupted_on_the_next_open(store_path: Path) -> None:
    _run_and_get_killed("""
        import sys
        sys.path.insert(0, "tests/llm")
        from test_store import make_record
        from plateflow.store import RunStore
        record = make_record("20260101-000000-killed")
        record.outcome, record.passed = None, False
        RunStore(sys.argv[1]).save_run(record)   # saved as running, never finished
    """, store_path)
    store = RunStore(store_path)
    record = store.get_run("20260101-000000-killed")
    assert record.outcome == INTERRUPTED and record.finished_at is not None
    assert "interrupted" in (record.error or "")
    assert [r.outcome for r in store.list_runs()] == [INTERRUPTED]


def test_a_run_of_a_live_process_stays_running(store_path: Path) -> None:
    store = RunStore(store_path)
    record = make_record("20260101-000000-alive")
    record.outcome = None
    store.save_run(record)  # this process owns it and is alive
    again = RunStore(store_path)
    assert again.get_run("20260101-000000-alive").outcome is None
    record.finished_at, record.outcome = "2026-01-01T00:01:00+00:00", "1st pass"
    again.save_run(record)
    assert RunStore(store_path).get_run("20260101-000000-alive").outcome == "1st pass"


def test_a_job_of_a_killed_server_is_interrupted(store_path: Path) -> None:
    RunStore(store_path)
    _run_and_get_killed("""
        import sys, sqlite3
        from plateflow.store.liveness import save_job
        db = sqlite3.connect(sys.argv[1], isolation_level=None)
        save_job(db, job_id="job-of-a-dead-server", kind="translate", status="running",
                 client="127.0.0.1", created_at="2026-01-01T00:00:00+00:00",
                 finished_at=None, run_id=None, error=None)
        db.close()
    """, store_path)
    store = RunStore(store_path)
    with store._connect() as db:
        job = load_job(db, "job-of-a-dead-server")
        save_job(db, job_id="job-of-this-process", kind="translate", status="queued",
                 client="", created_at="2026-01-01T00:00:00+00:00", finished_at=None,
                 run_id=None, error=None)
    assert job is not None and job["status"] == INTERRUPTED
    assert "server stopped" in job["error"]["message"]
    RunStore(store_path)
    with store._connect() as db:
        assert load_job(db, "job-of-this-process")["status"] == "queued"


@pytest.mark.parametrize(("prefix", "found"), [
    ("2026_", None), ("%", None), ("_", None), ("2026%01", None),
    ("20260101_1", "20260101_1aaaa"), ("2026010", "ambiguous"),
])
def test_run_id_prefixes_are_literal(store_path: Path, prefix: str, found: str | None) -> None:
    store = RunStore(store_path)
    for run_id in ("20260101_1aaaa", "20260101x1bbbb"):
        save(store, make_record(run_id))
    if found is None:
        with pytest.raises(InputError, match="no run"):
            store.get_run(prefix)
    elif found == "ambiguous":
        with pytest.raises(InputError, match="ambiguous"):
            store.get_run(prefix)
    else:
        assert store.get_run(prefix).id == found
