"""Translations through the API: the real offline loop, progress, cancel, errors, concurrency."""

from __future__ import annotations

import threading
import time

import pytest

from plateflow.model.layout_io import read_layout
from plateflow.store import RunStore

SHORT_ELISA = ("Sandwich ELISA (test text)\n"
               "1. Add 100 µL of standard or sample to each well. Incubate 1 hour at 37 °C.\n"
               "2. Aspirate and wash 3 times with 300 µL wash buffer.\n"
               "3. Add 100 µL of TMB substrate to each well. Incubate 15 minutes.\n"
               "4. Add 50 µL of stop solution to each well.\n"
               "5. Read the absorbance at 450 nm.\n")

IMPOSSIBLE = ("Plate overfill check\n"
              "1. Add 500 µL of sample to each well of the 96-well plate.\n"
              "2. Read the absorbance at 450 nm.\n")


@pytest.fixture
def elisa(repo):
    """The bundled ELISA example (text and layout) written for plateflow."""
    text = (repo / "examples" / "elisa_kit_manual.txt").read_text(encoding="utf-8")
    layout = read_layout(repo / "examples" / "elisa_kit_manual_layout.csv")
    return text, layout.model_dump(mode="json")


def run_job(client, body, timeout=60.0):
    started = client.post("/api/translate", json=body)
    assert started.status_code == 202, started.text
    job_id = started.json()["id"]
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(f"/api/jobs/{job_id}").json()
        if job["status"] not in ("queued", "running"):
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} did not finish in {timeout} s")


def test_bundled_elisa_passes_with_turns_review_and_a_stored_run(client, elisa, store_path):
    text, layout = elisa
    job = run_job(client, {"text": text, "layout": layout})
    assert job["status"] == "done", job["error"]
    run = job["result"]
    assert run["passed"] and run["outcome"] == "1st pass"
    turns = [e for e in job["events"] if e["type"] == "attempt"]
    assert [t["number"] for t in turns] == [1] and turns[0]["passed"]
    assert turns[0]["manual"] is not None and turns[0]["instrument"]
    assert "<INSTRUMENT>" in turns[0]["tagged"]
    stages = [e["stage"] for e in job["events"] if e["type"] == "stage"]
    assert stages[:3] == ["parse", "compile", "simulate"]
    assert run["verdict"]["ok"] and run["command_count"] > 0
    with_source = [s for s in run["steps"] if s["source"]]
    assert with_source and all(s["source"]["match"] in text for s in with_source)
    assert all(s["commands"] for s in run["steps"] if s["op"] in ("dispense", "wash"))
    stored = RunStore(store_path).get_run(run["run_id"])
    assert stored.passed and stored.protocol_text == text and len(stored.attempts) == 1


def test_impossible_volume_is_rejected_and_cannot_be_approved(client):
    job = run_job(client, {"text": IMPOSSIBLE})
    assert job["status"] == "done", job["error"]
    run = job["result"]
    assert not run["passed"] and run["outcome"] == "final fail"
    reason = run["verdict"]["rejection"]["reason"]
    assert "500" in reason and "360" in reason  # the volume and the 96-well capacity
    assert all(not d["verified"] for d in run["downloads"])
    refused = client.post(f"/api/runs/{run['run_id']}/approve", json={"by": "me"})
    assert refused.status_code == 422


def test_script_tags_come_back_as_data_never_as_markup(client):
    text = "<script>alert('x')</script> kit\nAdd 100 µL of <b>buffer</b> to each well.\n"
    job = run_job(client, {"text": text})
    assert job["status"] in ("done", "failed")
    response = client.get(f"/api/jobs/{job['id']}")
    assert response.headers["content-type"].startswith("application/json")
    if job["status"] == "done":
        stored = RunStore(client.app.state.settings.store_path).get_run(job["result"]["run_id"])
        assert stored.protocol_text == text


def test_bad_requests_are_refused_before_any_job_starts(client):
    cases = [
        ({"text": "   "}, "empty"),
        ({"text": "a\x00b"}, "binary"),
        ({"text": "Add 100 µL of buffer to each well. " * 300 + "\x00"}, "binary"),  # past 8 kB
        ({"text": "Add 100 µL.", "parser": "gpt-5"}, "unknown model spec"),
        ({"text": "Add 100 µL.", "attempts": 0}, "attempts"),
        ({"text": "Add 100 µL.", "layout": {"plate": {"size": 96},
                                           "wells": [{"well": "Z9", "role": "blank"}]}}, "Z9"),
    ]
    for body, words in cases:
        response = client.post("/api/translate", json=body)
        assert response.status_code == 422, body
        assert words in response.json()["error"]["message"], response.json()
    assert client.get("/api/jobs/nope").status_code == 404


def test_a_protocol_over_the_size_limit_is_refused(client):
    response = client.post("/api/translate", json={"text": "x" * 1_000_001})
    assert response.status_code == 422
    assert "at most 1000000" in response.json()["error"]["message"]
    response = client.post("/api/translate", json={"text": "x" * 2_100_000})
    assert response.status_code == 413


def test_concurrent_translations_each_get_their_own_complete_run(store_path):
    from fastapi.testclient import TestClient

    from plateflow.web.app import create_app

    # Seven at once from one client: this test raises the per-client limit.
    client = TestClient(create_app(store_path=store_path, per_client=10, max_queue=10))
    bodies = [{"text": SHORT_ELISA + f"Note {i}: batch {i}.\n", "name": f"batch-{i}"}
              for i in range(6)]
    bodies.append({"text": IMPOSSIBLE, "name": "overfill"})
    jobs: dict[str, dict] = {}

    def go(body):
        jobs[body["name"]] = run_job(client, body, timeout=120)

    threads = [threading.Thread(target=go, args=(body,)) for body in bodies]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    store = RunStore(store_path)
    runs = {r.protocol_name: r for r in store.list_runs(limit=100)}
    assert set(runs) == {b["name"] for b in bodies}
    for body in bodies:
        job = jobs[body["name"]]
        assert job["status"] == "done"
        record = store.get_run(job["result"]["run_id"])
        assert record.protocol_text == body["text"]  # no cross-talk between requests
        assert len(record.attempts) == record.attempts_max or record.passed or \
            record.outcome == "final fail"
        assert record.passed == (body["name"] != "overfill")
    assert len({j["result"]["run_id"] for j in jobs.values()}) == len(bodies)


def test_cancel_stops_a_slow_run_between_stages_and_keeps_it_marked(client, store_path):
    """The parser is the real offline parser behind a delay (a test double for a slow LLM),
    running in the job's worker process."""
    import web_workers

    client.app.state.translation_work = web_workers.slow_translation
    started = client.post("/api/translate", json={"text": SHORT_ELISA}).json()
    deadline = time.monotonic() + 30
    while not client.get(f"/api/jobs/{started['id']}").json()["events"]:
        assert time.monotonic() < deadline, "the worker never started parsing"
        time.sleep(0.05)
    cancelled = client.post(f"/api/jobs/{started['id']}/cancel").json()
    assert cancelled["cancel_requested"]
    deadline = time.monotonic() + 20
    while client.get(f"/api/jobs/{started['id']}").json()["status"] == "running":
        assert time.monotonic() < deadline
        time.sleep(0.05)
    job = client.get(f"/api/jobs/{started['id']}").json()
    assert job["status"] == "cancelled" and job["result"] is None
    (summary,) = RunStore(store_path).list_runs()
    assert not summary.passed and "interrupted" in (summary.error or "")
