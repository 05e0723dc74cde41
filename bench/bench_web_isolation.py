"""Benchmark: does the server keep answering while a hostile translation runs?

Starts the web app behind a real uvicorn on a free 127.0.0.1 port and measures the
latency of ``GET /api/runs`` (median and worst of N requests, one connection):

1. idle;
2. while a hostile protocol posted to ``POST /api/translate`` is being translated
   (one long word, and a long run of digits and units: shapes that were slow for
   the parser; ``--size`` characters each);
3. while a job holds its interpreter in one long C call (``sum(range(N))``, never
   releasing the GIL: the worst a parser bug could do).

Each case runs twice: with the server's translations in worker processes (what
``plateflow serve`` does) and, as the paired baseline, in threads of the server
process (the old design).  Uses a temporary store.

    python bench/bench_web_isolation.py                 # 30 GETs per case
    python bench/bench_web_isolation.py --quick         # 10
    python bench/bench_web_isolation.py --size 40000    # the issue's 40 000 characters
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import socket
import statistics
import sys
import tempfile
import threading
import time
from functools import partial
from pathlib import Path


def hostile(size: int) -> dict[str, str]:
    """Protocol texts of ``size`` characters in shapes that were slow for the parser."""
    return {"one long word": "x" * size,
            "digits and units": ("1 µL 2 mL 3 µl " * (size // 10 + 1))[:size]}


def hold_the_interpreter(context: object, *, terms: int = 60_000_000, **_: object) -> dict:
    """One long C-level loop that never releases the GIL."""
    return {"total": sum(range(terms))}


def serve(app):  # -> (server, port)
    import uvicorn

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port,
                                           log_level="critical"))
    threading.Thread(target=server.run, daemon=True).start()
    deadline = time.monotonic() + 30
    while not server.started:
        if time.monotonic() > deadline:
            raise SystemExit("uvicorn did not start")
        time.sleep(0.05)
    return server, port


def gets(port: int, count: int, timeout: float) -> list[float]:
    """GET latencies; a GET without an answer in ``timeout`` ends the series (as inf)."""
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    times = []
    for _ in range(count):
        started = time.perf_counter()
        try:
            connection.request("GET", "/api/runs?limit=5")
            connection.getresponse().read()
        except (TimeoutError, ConnectionError, http.client.HTTPException):
            times.append(float("inf"))  # no answer (or the connection dropped)
            break
        times.append(time.perf_counter() - started)
    connection.close()
    return times


def post(port: int, text: str) -> str:
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    connection.request("POST", "/api/translate", body=json.dumps({"text": text}),
                       headers={"content-type": "application/json"})
    answer = json.loads(connection.getresponse().read())
    connection.close()
    return answer["id"]


def status(port: int, job_id: str) -> str:
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    connection.request("GET", f"/api/jobs/{job_id}")
    answer = json.loads(connection.getresponse().read())
    connection.close()
    return answer["status"]


def wait_done(port: int, job_id: str, limit_s: float = 600) -> float:
    started = time.monotonic()
    while status(port, job_id) in ("queued", "running"):
        if time.monotonic() - started > limit_s:
            break
        time.sleep(0.1)
    return time.monotonic() - started


def line(label: str, times: list[float], note: str = "") -> str:
    if times[-1] == float("inf"):
        return (f"  {label:<34} a GET got no answer within the timeout (after "
                f"{len(times) - 1} answered)  {note}")
    return (f"  {label:<34} median {statistics.median(times) * 1000:8.1f} ms   "
            f"worst {max(times) * 1000:8.1f} ms  {note}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10 GETs per case")
    parser.add_argument("--size", type=int, default=15_000,
                        help="characters of each hostile text (default 15000)")
    parser.add_argument("--timeout", type=float, default=20.0,
                        help="seconds a GET may take before it counts as unanswered")
    args = parser.parse_args()
    count = 10 if args.quick else 30
    os.environ["PLATEFLOW_HOME"] = tempfile.mkdtemp(prefix="plateflow-bench-iso-")
    sys.path.insert(0, str(Path(__file__).resolve().parent))  # for the worker processes
    from plateflow.web.app import create_app

    for isolation in ("process", "thread"):
        app = create_app(store_path=Path(os.environ["PLATEFLOW_HOME"]) / f"{isolation}.sqlite",
                         per_client=10)
        app.state.jobs.isolation = isolation
        server, port = serve(app)
        print(f"translations in {'worker processes' if isolation == 'process' else 'threads'}"
              f" (hostile texts of {args.size} characters):")
        print(line("idle", gets(port, count, args.timeout)))
        for name, text in hostile(args.size).items():
            job = post(port, text)
            times = gets(port, count, args.timeout)
            running = status(port, job) == "running"
            total = wait_done(port, job)
            print(line(f"hostile text: {name}", times,
                       f"(job {'still running' if running else 'finished'} after the GETs; "
                       f"done {total:.1f} s later)"))
        import bench_web_isolation as self_module  # picklable by module name

        app.state.translation_work = partial(self_module.hold_the_interpreter)
        job = post(port, "Add 100 µL of sample to each well.")
        while status(port, job) == "queued":
            time.sleep(0.05)
        times = gets(port, count, args.timeout)
        running = status(port, job) == "running"
        wait_done(port, job)
        print(line("a job holding the GIL", times,
                   f"(job {'still running' if running else 'finished'} after the GETs)"))
        server.should_exit = True
        time.sleep(0.5)


if __name__ == "__main__":
    main()
