"""The web server under attack (issue 12 points 2, 4, 5, 6): allow-listed models, no key
in anything served, admission control, isolation of translations, origin checks, limits.

Every server here listens on 127.0.0.1; every request loop is bounded in count and time.
"""

from __future__ import annotations

import http.client
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from functools import partial
from pathlib import Path

import web_workers
from fastapi import FastAPI
from fastapi.testclient import TestClient

from plateflow.web.app import create_app

REPO = Path(__file__).resolve().parents[2]
KEY = "pf-web-echo-secret-9876543210"
TEXT = ("Simple plate test\n1. Add 100 µL of sample to each well.\n"
        "2. Read the absorbance at 450 nm.\n")


@contextmanager
def served(app: FastAPI) -> Iterator[tuple[str, int]]:
    """The app behind a real uvicorn on a free loopback port, in a thread."""
    import uvicorn

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port,
                                           log_level="critical"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not server.started:
        assert time.monotonic() < deadline, "uvicorn did not start"
        time.sleep(0.05)
    try:
        yield "127.0.0.1", port
    finally:
        server.should_exit = True
        thread.join(timeout=10)


def wait_job(client: TestClient, job_id: str, timeout: float = 60) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(f"/api/jobs/{job_id}").json()
        if job["status"] not in ("queued", "running"):
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} did not finish in {timeout} s")


# --- point 2: the allow-list --------------------------------------------------------------

def test_without_an_allow_list_only_the_offline_rules_are_offered_and_accepted(client):
    options = client.get("/api/options").json()
    assert [p["id"] for p in options["parsers"]] == ["rules"]
    assert [p["id"] for p in options["validators"]] == ["rules"]
    for spec in ("openai-compatible:http://127.0.0.1:9/v1#m", "llamacpp:/etc/passwd",
                 "openai:gpt-4.1", "anthropic:claude-sonnet-4-6"):
        for role in ("parser", "validator"):
            response = client.post("/api/translate", json={"text": TEXT, role: spec})
            assert response.status_code == 400, (role, spec, response.text)
            message = response.json()["error"]["message"]
            assert "not offered by this server" in message and "--model" in message


def test_the_page_shows_exactly_the_operators_list_and_nothing_else_runs(
        store_path, monkeypatch):
    allowed = "openai-compatible:http://127.0.0.1:9/v1#local"
    client = TestClient(create_app(store_path=store_path, models=[allowed, "openai:gpt-4.1"]))
    options = client.get("/api/options").json()
    assert [p["id"] for p in options["parsers"]] == ["rules", allowed, "openai:gpt-4.1"]
    assert options["parsers"] == options["validators"]
    # same spec spelled with a trailing slash: still the one on the list
    client.app.state.translation_work = web_workers.sleeper
    ok = client.post("/api/translate", json={
        "text": TEXT, "parser": "openai-compatible:http://127.0.0.1:9/v1/#local"})
    assert ok.status_code == 202, ok.text
    client.post(f"/api/jobs/{ok.json()['id']}/cancel")
    other = client.post("/api/translate", json={
        "text": TEXT, "parser": "openai-compatible:http://attacker.example/v1#local"})
    assert other.status_code == 400
    monkeypatch.setenv("PLATEFLOW_SERVE_MODELS", "anthropic:claude-x, rules")
    from_env = TestClient(create_app(store_path=store_path)).get("/api/options").json()
    assert [p["id"] for p in from_env["parsers"]] == ["rules", "anthropic:claude-x"]


def test_the_config_file_can_hold_the_allow_list(store_path, tmp_path, monkeypatch):
    config = tmp_path / "config.toml"
    config.write_text('[server]\nmodels = ["openai-compatible:http://gpu:8000/v1#q"]\n')
    monkeypatch.setenv("PLATEFLOW_CONFIG", str(config))
    options = TestClient(create_app(store_path=store_path)).get("/api/options").json()
    assert [p["id"] for p in options["parsers"]] == ["rules",
                                                     "openai-compatible:http://gpu:8000/v1#q"]


# --- point 4: an endpoint that echoes the key --------------------------------------------------

def test_an_echoed_key_is_in_no_job_run_list_or_report(store_path, monkeypatch):
    sys.path.insert(0, str(REPO / "tests" / "llm"))
    from llm_http_fakes import HostileServer

    with HostileServer("echo") as server:
        spec = f"openai-compatible:{server.url}#m"
        monkeypatch.setenv("OPENAI_COMPATIBLE_API_KEY", KEY)
        monkeypatch.setenv("OPENAI_COMPATIBLE_BASE_URL", server.url)
        client = TestClient(create_app(store_path=store_path, models=[spec]))
        started = client.post("/api/translate", json={"text": TEXT, "parser": spec})
        assert started.status_code == 202, started.text
        job = wait_job(client, started.json()["id"])
        assert server.seen == [f"Bearer {KEY}"]  # the key went out and came back
    served_texts = [json.dumps(job), client.get("/api/runs").text]
    # A server that answered no call keeps no run (issue 15): the job's error says why.
    run_id = (job.get("result") or {}).get("run_id") or job.get("run_id")
    if run_id:
        served_texts.append(client.get(f"/api/runs/{run_id}").text)
        for name in ("report.md", "commands.json", "structured.json", "commands.txt"):
            response = client.get(f"/api/runs/{run_id}/download/{name}")
            if response.status_code == 200:
                served_texts.append(response.text)
    assert any("you sent" in text for text in served_texts)  # the error is shown ...
    for text in served_texts:
        assert KEY not in text  # ... without the key


# --- point 5: admission control, isolation, restarts ---------------------------------------------

def test_one_client_gets_429_and_a_full_server_503(store_path):
    client = TestClient(create_app(store_path=store_path, max_jobs=1, max_queue=1,
                                   per_client=2))
    client.app.state.translation_work = web_workers.sleeper
    client.app.state.jobs.cancel_grace_s = 0.2
    first = client.post("/api/translate", json={"text": TEXT})
    second = client.post("/api/translate", json={"text": TEXT})
    third = client.post("/api/translate", json={"text": TEXT})
    assert (first.status_code, second.status_code, third.status_code) == (202, 202, 429)
    assert "at most 2" in third.json()["error"]["message"] and third.headers["retry-after"]
    client.app.state.jobs.per_client = 5
    full = client.post("/api/translate", json={"text": TEXT})
    assert full.status_code == 503 and "busy" in full.json()["error"]["message"]
    assert full.headers["retry-after"]
    for job in (first, second):
        client.post(f"/api/jobs/{job.json()['id']}/cancel")
    assert wait_job(client, first.json()["id"], 30)["status"] == "cancelled"


def test_gets_are_answered_while_a_translation_holds_its_interpreter(store_path):
    app = create_app(store_path=store_path)
    app.state.translation_work = partial(web_workers.hold_the_interpreter, terms=60_000_000)
    with served(app) as (host, port):
        connection = http.client.HTTPConnection(host, port, timeout=30)
        connection.request("POST", "/api/translate", body=json.dumps({"text": TEXT}),
                           headers={"content-type": "application/json"})
        job_id = json.loads(connection.getresponse().read())["id"]
        deadline = time.monotonic() + 30
        while True:  # until the worker is busy
            connection.request("GET", f"/api/jobs/{job_id}")
            if json.loads(connection.getresponse().read())["status"] == "running":
                break
            assert time.monotonic() < deadline
            time.sleep(0.05)
        time.sleep(0.3)  # well inside the worker's long call now
        latencies = []
        for _ in range(10):
            started = time.monotonic()
            connection.request("GET", "/api/runs")
            assert connection.getresponse().read()
            latencies.append(time.monotonic() - started)
        connection.request("GET", f"/api/jobs/{job_id}")
        status = json.loads(connection.getresponse().read())["status"]
        deadline = time.monotonic() + 120
        while True:  # the hostile work itself ran (and finished) in the worker
            connection.request("GET", f"/api/jobs/{job_id}")
            job = json.loads(connection.getresponse().read())
            if job["status"] != "running" or time.monotonic() > deadline:
                break
            time.sleep(0.1)
        connection.close()
    assert job["status"] == "done" and job["result"]["total"] > 0, job
    # Had the translation shared the server's interpreter, the GETs would have waited
    # for it to finish; they were all answered while it still ran.
    assert status == "running", (status, latencies)
    assert max(latencies) < 5.0, latencies


def test_a_restart_shows_the_running_job_a_killed_server_lost_and_starts_its_queued_one(
        store_path):
    script = f"""
import os, signal, sys
sys.path.insert(0, {str(Path(__file__).parent)!r})
import web_workers
from functools import partial
from fastapi.testclient import TestClient
from plateflow.web.app import create_app
client = TestClient(create_app(store_path={str(store_path)!r}, max_jobs=1, per_client=5))
client.app.state.translation_work = partial(web_workers.sleeper, seconds=3)
ids = [client.post("/api/translate", json={{"text": "Add 1 uL."}}).json()["id"]
       for _ in range(2)]
import time
while client.get(f"/api/jobs/{{ids[0]}}").json()["status"] != "running":
    time.sleep(0.02)  # the first has started, the second waits for the one worker
print(" ".join(ids), flush=True)
os.kill(os.getpid(), signal.SIGKILL)
"""
    result = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True,
                            text=True, timeout=60,
                            env={**os.environ, "PYTHONPATH": str(REPO)})
    assert result.returncode == -signal.SIGKILL, result.stderr
    running, queued = result.stdout.split()
    client = TestClient(create_app(store_path=store_path))
    job = client.get(f"/api/jobs/{running}")
    assert job.status_code == 200, job.text
    assert job.json()["status"] == "interrupted"
    assert "server stopped" in job.json()["error"]["message"]
    # The queued one had not started: the restarted server starts it from its stored request.
    deadline = time.monotonic() + 60
    while (job := client.get(f"/api/jobs/{queued}").json())["status"] in ("queued", "running"):
        assert time.monotonic() < deadline, job
        time.sleep(0.1)
    assert job["status"] == "done" and job["result"]["run_id"], job
    client.app.state.jobs.shutdown()


# --- point 6: the smaller ones ------------------------------------------------------------------

def test_cancel_and_other_posts_refuse_a_cross_site_origin(client):
    client.app.state.translation_work = web_workers.sleeper
    client.app.state.jobs.cancel_grace_s = 0.2
    job = client.post("/api/translate", json={"text": TEXT}).json()
    url = f"/api/jobs/{job['id']}/cancel"
    for headers in ({"origin": "http://evil.example"}, {"sec-fetch-site": "cross-site"},
                    {"origin": "null"}, {"sec-fetch-site": "same-site"}):
        refused = client.post(url, headers=headers)
        assert refused.status_code == 403, headers
        assert "another web site" in refused.json()["error"]["message"]
    assert client.get(f"/api/jobs/{job['id']}").json()["cancel_requested"] is False
    assert client.post("/api/translate", json={"text": TEXT},
                       headers={"origin": "http://evil.example"}).status_code == 403
    same = client.post(url, headers={"origin": "http://testserver",
                                     "sec-fetch-site": "same-origin"})
    assert same.status_code == 200 and same.json()["cancel_requested"] is True


def test_api_docs_load_nothing_from_a_cdn(client):
    assert client.get("/api/docs").status_code == 404
    assert client.get("/api/openapi.json").status_code == 200
    for path in ("/", "/api/docs", "/api/redoc"):
        assert "cdn." not in client.get(path).text


def test_a_streamed_body_over_the_limit_gets_413(store_path):
    app = create_app(store_path=store_path, max_body_bytes=10_000)
    with served(app) as (host, port):
        connection = http.client.HTTPConnection(host, port, timeout=30)
        chunks = (b"x" * 4096 for _ in range(10))  # 40 kB, sent chunked (no length)
        connection.request("POST", "/api/translate", body=chunks,
                           headers={"content-type": "application/json"},
                           encode_chunked=True)
        response = connection.getresponse()
        body = json.loads(response.read())
        connection.close()
    assert response.status == 413 and "larger than" in body["error"]["message"]


def test_an_internal_error_keeps_the_connection_open(store_path):
    app = create_app(store_path=store_path)

    def boom() -> dict:
        raise RuntimeError("a bug")

    app.add_api_route("/api/test-boom", boom, methods=["GET"])
    with served(app) as (host, port):
        connection = http.client.HTTPConnection(host, port, timeout=30)
        connection.request("GET", "/api/test-boom")
        first = connection.getresponse()
        payload = json.loads(first.read())
        sock = connection.sock
        connection.request("GET", "/api/options")
        second = connection.getresponse()
        second.read()
        same_socket = connection.sock is sock
        connection.close()
    assert first.status == 500 and payload["error"]["kind"] == "InternalError"
    assert "Traceback" not in json.dumps(payload) and "a bug" not in json.dumps(payload)
    assert not first.will_close and same_socket and second.status == 200
