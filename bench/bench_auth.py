"""Time what accounts cost a request: the access check, a sign-in, an audit write.

Run from the repository root::

    python bench/bench_auth.py [--requests 300]

It prints the median time of ``GET /api/runs`` (an empty store, in-process client) on a
single-user server, with a session cookie and with an API token; the time of one
sign-in (argon2id with argon2-cffi's default cost); and of one audit event.
Figures only: nothing is asserted.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path


def _median_ms(call, n: int) -> float:
    times = []
    for _ in range(n):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--requests", type=int, default=300)
    args = parser.parse_args()
    from fastapi.testclient import TestClient

    from plateflow.store import RunStore, accounts, audit
    from plateflow.web.app import create_app

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "runs.sqlite"
        store = RunStore(path)
        accounts.add_user(store, "ann", "author", "ann-password-1")
        token = accounts.add_token(store, "ann")
        with TestClient(create_app(store_path=path)) as single:
            plain = _median_ms(lambda: single.get("/api/runs"), args.requests)
        with TestClient(create_app(store_path=path, accounts=True)) as shared:
            shared.get("/login")
            headers = {"x-csrf-token": shared.cookies.get("pf_csrf")}
            sign_in = _median_ms(lambda: shared.post(
                "/api/login", json={"name": "ann", "password": "ann-password-1"},
                headers=headers), 10)
            cookie = _median_ms(lambda: shared.get("/api/runs"), args.requests)
            shared.cookies.clear()
            bearer = {"authorization": f"Bearer {token}"}
            with_token = _median_ms(lambda: shared.get("/api/runs", headers=bearer),
                                    args.requests)
        event = _median_ms(lambda: audit.record(store, "download", "ann", "run-1"), 100)
    print(f"GET /api/runs, single user   {plain:7.2f} ms")
    print(f"GET /api/runs, session       {cookie:7.2f} ms")
    print(f"GET /api/runs, API token     {with_token:7.2f} ms")
    print(f"POST /api/login (argon2id)   {sign_in:7.2f} ms")
    print(f"one audit event              {event:7.2f} ms")


if __name__ == "__main__":
    main()
