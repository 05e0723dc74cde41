"""Several server processes on one store: job rows answer any process's poll and cancel,
survive the process that ran them, and runs written at once by many processes all land."""

from __future__ import annotations

import multiprocessing
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

from records import make_record, save

from plateflow.store import RunStore
from plateflow.store.liveness import INTERRUPTED
from plateflow.web.jobs import JobManager

REPO = Path(__file__).resolve().parents[2]


def _slow_work(context) -> dict:
    context.progress({"attempt": 1, "passed": False})
    for _ in range(200):
        context.raise_if_cancelled()
        time.sleep(0.02)
    return {"run_id": "never"}


def _quick_work(context) -> dict:
    context.progress({"attempt": 1, "passed": True})
    return {"run_id": "20260501-000000-quick1", "verified": True}


def test_another_process_answers_a_poll_from_the_row(store_url: str) -> None:
    running, other = (JobManager(store_path=store_url) for _ in range(2))
    job = running.submit("translate", _quick_work, client="10.0.0.8")
    assert running.wait(job["id"], timeout=10)["status"] == "done"
    seen = other.wait(job["id"], timeout=10)  # not in this manager's memory: the store's row
    assert not other.is_local(job["id"])
    assert seen["status"] == "done" and seen["result"]["verified"] is True
    assert seen["events"] == [{"attempt": 1, "passed": True}] and seen["event_count"] == 1
    assert other.get(job["id"], since=1)["events"] == []
    assert other.get("no-such-job") is None and other.cancel("no-such-job") is None


def test_a_cancel_asked_of_another_process_stops_the_job(store_url: str) -> None:
    running, other = (JobManager(store_path=store_url, isolation="process") for _ in range(2))
    job = running.submit("translate", _slow_work)
    deadline = time.monotonic() + 10
    while (other.get(job["id"]) or {}).get("status") != "running":
        assert time.monotonic() < deadline, "the job never started"
        time.sleep(0.05)
    assert other.cancel(job["id"])["cancel_requested"] is True
    assert running.wait(job["id"], timeout=15)["status"] == "cancelled"
    assert other.wait(job["id"], timeout=10)["status"] == "cancelled"
    running.shutdown()
    other.shutdown()


def test_a_job_row_outlives_its_killed_server_process(store_url: str) -> None:
    script = textwrap.dedent("""
        import os, signal, sys, time
        sys.path.insert(0, "tests/store")
        from test_shared_jobs import _slow_work
        from plateflow.web.jobs import JobManager
        jobs = JobManager(store_path=sys.argv[1])
        job = jobs.submit("translate", _slow_work)
        from plateflow.store import RunStore
        while not RunStore(sys.argv[1]).get_job(job["id"])["events"]:
            time.sleep(0.01)  # running, its first event written
        print(job["id"], flush=True)
        os.kill(os.getpid(), signal.SIGKILL)
    """)
    done = subprocess.run([sys.executable, "-c", script, store_url], cwd=REPO, timeout=60,
                          env={**os.environ, "PYTHONPATH": str(REPO)},
                          capture_output=True, text=True)
    assert done.returncode == -signal.SIGKILL, done.stderr
    job_id = done.stdout.strip()
    restarted = JobManager(store_path=store_url)  # opening the store recovers the dead's jobs
    seen = restarted.get(job_id)
    assert seen["status"] == INTERRUPTED and seen["finished"]
    assert "start the translation again" in seen["error"]["message"]
    assert seen["events"] == [{"attempt": 1, "passed": False}]


def _writer(args: tuple[str, int]) -> int:
    url, worker = args
    store = RunStore(url)
    for n in range(10):
        save(store, make_record(f"20260502-{worker:06d}-{n:06d}", attempts=2))
        store.attach(f"20260502-{worker:06d}-{n:06d}", "analysis", {"n": n})
    return worker


def test_runs_written_by_many_processes_at_once_all_land(store_url: str) -> None:
    RunStore(store_url)
    with multiprocessing.get_context("spawn").Pool(4) as pool:
        assert sorted(pool.map(_writer, [(store_url, w) for w in range(6)])) == list(range(6))
    store = RunStore(store_url)
    runs = store.list_runs(limit=1000)
    assert len(runs) == 60 and all(r.attempts_used == 2 for r in runs)
    with store.connect() as db:
        ids = [r[0] for r in db.execute("SELECT id FROM artifacts ORDER BY id")]
    assert len(ids) == len(set(ids)) == 60
