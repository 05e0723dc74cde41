"""Load bench: N concurrent clients x M translations against `plateflow serve --processes P`.

Starts a real server (P uvicorn worker processes, W translation workers each) on the
given store, then N client threads each POST M translations (the bundled ELISA lab
note, rules parser and validator), wait for each job (long polling, which lands on
any of the P processes) and read the run back.  Counted:

* lost: a job that finished ``done`` but whose run the store does not have, a job the
  server forgot (404), or a done job without a run id;
* errors: an HTTP error (5xx, or 4xx other than 429/503 admission refusals), a job that
  ``failed``/``interrupted``, a client exception;
* refused: 429/503 admission answers (retried after Retry-After; not an error).

At the end the store is counted directly: runs in the store == done jobs.

    export PLATEFLOW_TEST_PG_URL=$(.ci/postgres)
    python bench/bench_store_load.py --clients 8 --translations 50 --processes 4

Every client comes from 127.0.0.1, so the per-client limit is raised (--per-client).
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import httpx

REPO = Path(__file__).resolve().parents[1]
PROTOCOL = REPO / "examples" / "elisa_lab_note.txt"


@dataclass
class Tally:
    done: int = 0
    lost: int = 0
    errors: int = 0
    refused: int = 0
    latencies: list[float] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    run_ids: set[str] = field(default_factory=set)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def note(self, kind: str, text: str) -> None:
        with self.lock:
            setattr(self, kind, getattr(self, kind) + 1)
            if len(self.notes) < 20:
                self.notes.append(f"{kind}: {text}")


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def _one(client: httpx.Client, body: dict, tally: Tally) -> None:
    started = time.monotonic()
    while True:
        response = client.post("/api/translate", json=body)
        if response.status_code in (429, 503):
            with tally.lock:
                tally.refused += 1
            time.sleep(min(float(response.headers.get("retry-after", "1")), 2.0))
            continue
        break
    if response.status_code != 202:
        tally.note("errors", f"POST {response.status_code} {response.text[:120]}")
        return
    job_id, since = response.json()["id"], 0
    while True:
        waited = client.get(f"/api/jobs/{job_id}/wait", params={"since": since, "timeout": 20})
        if waited.status_code == 404:
            tally.note("lost", f"job {job_id} forgotten by the server")
            return
        if waited.status_code != 200:
            tally.note("errors", f"wait {waited.status_code} {waited.text[:120]}")
            return
        job = waited.json()
        since = job["event_count"]
        if job["status"] not in ("queued", "running"):
            break
    if job["status"] != "done":
        tally.note("errors", f"job {job_id} {job['status']}: {job.get('error')}")
        return
    run_id = (job.get("result") or {}).get("run_id") or job.get("run_id")
    if not run_id:
        tally.note("lost", f"job {job_id} done without a run id")
        return
    run = client.get(f"/api/runs/{run_id}")
    if run.status_code != 200:
        tally.note("lost", f"run {run_id} of job {job_id}: GET {run.status_code}")
        return
    with tally.lock:
        tally.done += 1
        tally.run_ids.add(run_id)
        tally.latencies.append(time.monotonic() - started)


def _client(url: str, body: dict, count: int, tally: Tally) -> None:
    with httpx.Client(base_url=url, timeout=120) as client:
        for _ in range(count):
            try:
                _one(client, body, tally)
            except httpx.HTTPError as exc:
                tally.note("errors", f"{type(exc).__name__}: {exc}")


def _start_server(args: argparse.Namespace, port: int, log: Path) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    env.pop("PLATEFLOW_CONFIG", None)
    command = [sys.executable, "-m", "plateflow", "serve", "--port", str(port),
               "--log-level", "info" if args.log else "warning",
               "--store", args.store, "--processes", str(args.processes),
               "--workers", str(args.workers), "--max-queue", "1000",
               "--per-client", "100"]
    process = subprocess.Popen(command, cwd=REPO, env=env, stdout=log.open("w"),
                               stderr=subprocess.STDOUT, start_new_session=True)
    deadline = time.monotonic() + 180  # P processes import the app on a busy machine
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"http://127.0.0.1:{port}/api/options", timeout=1).status_code == 200:
                return process
        except httpx.HTTPError:
            pass
        if process.poll() is not None:
            break
        time.sleep(0.3)
    _stop(process)
    sys.exit("the server did not start:\n" + log.read_text())


def _stop(process: subprocess.Popen) -> None:
    """Stop the server and its worker processes (its own process group)."""
    try:
        os.killpg(process.pid, signal.SIGTERM)
        process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _runs_in_store(store: str, ids: set[str]) -> int:
    from plateflow.store import RunStore

    with RunStore(store).connect() as db:
        found = {row[0] for row in db.execute("SELECT id FROM runs")}
    return len(ids & found)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--store", default=os.environ.get("PLATEFLOW_TEST_PG_URL"),
                        help="store URL (default $PLATEFLOW_TEST_PG_URL)")
    parser.add_argument("--clients", type=int, default=8)
    parser.add_argument("--translations", type=int, default=50, help="per client")
    parser.add_argument("--processes", type=int, default=4, help="server processes")
    parser.add_argument("--workers", type=int, default=2, help="translations per process")
    parser.add_argument("--log", help="keep the server's log in this file")
    args = parser.parse_args()
    if not args.store:
        sys.exit("give --store URL or set PLATEFLOW_TEST_PG_URL (e.g. $(.ci/postgres))")
    body = {"text": PROTOCOL.read_text(encoding="utf-8"), "name": PROTOCOL.name,
            "parser": "rules", "validator": "rules", "attempts": 1}
    port = _free_port()
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(args.log) if args.log else Path(tmp) / "serve.log"
        server = _start_server(args, port, log)
        tally = Tally()
        started = time.monotonic()
        try:
            threads = [threading.Thread(target=_client, args=(f"http://127.0.0.1:{port}", body,
                                                              args.translations, tally))
                       for _ in range(args.clients)]
            for thread in threads:
                thread.start()
            for thread in threads:
                thread.join()
        finally:
            wall = time.monotonic() - started
            _stop(server)
    total = args.clients * args.translations
    stored = _runs_in_store(args.store, tally.run_ids)
    lat = sorted(tally.latencies) or [0.0]
    print(f"store: {args.store.split('@')[-1]}  server: {args.processes} processes x "
          f"{args.workers} translation workers  clients: {args.clients} x {args.translations}")
    print(f"translations: {total}  done: {tally.done}  lost: {tally.lost}  "
          f"errors: {tally.errors}  refused (retried): {tally.refused}")
    print(f"runs of done jobs found in the store: {stored} of {len(tally.run_ids)}")
    p95 = lat[int(0.95 * (len(lat) - 1))]
    print(f"wall: {wall:.1f} s  throughput: {tally.done / wall:.2f} translations/s  "
          f"latency p50 {statistics.median(lat):.2f} s  p95 {p95:.2f} s")
    for note in tally.notes:
        print("  " + note)
    if tally.lost or tally.errors or stored != tally.done:
        sys.exit(1)


if __name__ == "__main__":
    main()
