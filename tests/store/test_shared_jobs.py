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


def _rebuild_quick(kind: str, payload: dict):
    assert kind == "translate" and payload["text"]
    return _quick_work


def test_a_queued_job_of_a_stopped_process_runs_in_another(store_url: str) -> None:
    stopping = JobManager(max_workers=1, max_queue=5, per_client=5, store_path=store_url)
    busy = stopping.submit("translate", _slow_work, payload={"text": "the busy one"})
    waiting = stopping.submit("translate", _slow_work, payload={"text": "Add 50 uL."})
    no_payload = stopping.submit("translate", _slow_work)
    assert stopping.get(waiting["id"])["status"] == "queued"
    stopping.shutdown()
    other = JobManager(store_path=store_url, rebuild=_rebuild_quick)
    seen = other.wait(waiting["id"], timeout=20)
    assert other.is_local(waiting["id"]) and seen["status"] == "done"
    assert seen["result"]["verified"] is True
    # a job without its request cannot move; the running one is not run twice
    assert other.get(no_payload["id"])["status"] == INTERRUPTED
    assert other.get(busy["id"])["status"] in (INTERRUPTED, "cancelled")
    other.shutdown()


def test_a_queued_job_of_a_killed_process_is_started_by_the_next(store_url: str) -> None:
    script = textwrap.dedent("""
        import os, signal, sys, time
        sys.path.insert(0, "tests/store")
        from test_shared_jobs import _slow_work
        from plateflow.store import RunStore
        from plateflow.web.jobs import JobManager
        jobs = JobManager(max_workers=1, store_path=sys.argv[1])
        first = jobs.submit("translate", _slow_work, payload={"text": "first"})
        second = jobs.submit("translate", _slow_work, payload={"text": "second"})
        while not RunStore(sys.argv[1]).get_job(first["id"])["events"]:
            time.sleep(0.01)
        print(first["id"], second["id"], flush=True)
        os.kill(os.getpid(), signal.SIGKILL)
    """)
    done = subprocess.run([sys.executable, "-c", script, store_url], cwd=REPO, timeout=60,
                          env={**os.environ, "PYTHONPATH": str(REPO)},
                          capture_output=True, text=True)
    assert done.returncode == -signal.SIGKILL, done.stderr
    first, second = done.stdout.split()
    restarted = JobManager(store_path=store_url, rebuild=_rebuild_quick)
    assert restarted.get(first)["status"] == INTERRUPTED  # it had started: not run again
    assert restarted.wait(second, timeout=20)["status"] == "done"
    restarted.shutdown()


def _claim_all(url: str) -> list[str]:
    store, got = RunStore(url), []
    while (claimed := store.claim_job()) is not None:
        got.append(claimed["id"])
    return got


def test_two_processes_never_claim_the_same_job(store_url: str) -> None:
    store = RunStore(store_url)
    ids = [f"job-{n:03d}" for n in range(30)]
    for n, job_id in enumerate(ids):
        store.save_job(job_id=job_id, kind="translate", status="queued", client="",
                       created_at=f"2026-05-01T00:00:{n:02d}+00:00", finished_at=None,
                       run_id=None, error=None, payload={"text": job_id})
        assert store.release_job(job_id)
    with multiprocessing.get_context("spawn").Pool(4) as pool:
        claimed = [job for got in pool.map(_claim_all, [store_url] * 4) for job in got]
    assert sorted(claimed) == ids  # each exactly once
    assert store.claim_job() is None
    assert not store.release_job("job-000") or store.get_job("job-000")["status"] == "queued"


def test_the_web_app_rebuilds_a_stored_translation_request(tmp_path) -> None:
    import pytest

    from plateflow.errors import InputError
    from plateflow.web.app import create_app

    app = create_app(store_path=tmp_path / "runs.sqlite")
    work = app.state.jobs._rebuild("translate", {"text": "Add 50 uL of buffer to A1.",
                                                 "parser": "rules", "validator": "rules"})
    assert work.keywords["text"] == "Add 50 uL of buffer to A1."
    with pytest.raises(InputError, match="is not offered by this server"):
        app.state.jobs._rebuild("translate", {"text": "x", "parser": "openai:gpt-x"})
    with pytest.raises(InputError, match="does not run 'export' jobs"):
        app.state.jobs._rebuild("export", {})
    app.state.jobs.shutdown()
