"""The review's step timeline: the µL each well holds after each instrument step."""

from __future__ import annotations

from tests.web.test_api_runs import make_run  # noqa: F401  (the fixture)


def test_the_timeline_follows_each_wells_ledger_to_its_final_volume(client, make_run):  # noqa: F811
    record = make_run("run-line", passed=True)
    line = client.get("/api/runs/run-line/timeline").json()
    steps = record.final.protocol.instrument
    assert line["simulated"] and len(line["points"]) == len(steps) + 1
    assert line["points"][0]["label"] == "before the run"
    assert line["points"][1]["label"] == f"after #1 {steps[0].op}"
    assert "A1" in line["wells"]
    for well in ("A1", "B1", "H12"):
        if well not in line["wells"]:
            continue
        history = client.get(f"/api/runs/run-line/wells/{well}").json()
        held = line["wells"][well]
        assert abs(held[-1] - history["final_volume_ul"]) < 1e-3
        before = sum(m["volume_ul"] for m in history["movements"] if m["step"] is None)
        assert abs(held[0] - before) < 1e-3  # what is in the well before the run
        assert all(v >= 0 for v in held)
        # A step that adds to the well and removes nothing raises its volume.
        for m in history["movements"]:
            only_adds = all(o["kind"] == "add" for o in history["movements"]
                            if o["step"] == m["step"])
            if m["step"] and only_adds:
                assert held[m["step"]] > held[m["step"] - 1]


def test_an_unknown_run_has_no_timeline(client):
    response = client.get("/api/runs/nope/timeline")
    assert response.status_code == 422 and "no run" in response.json()["error"]["message"]
