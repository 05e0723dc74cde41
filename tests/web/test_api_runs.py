"""Run history, review, approval and downloads through the API.

The runs here are assembled by the test from real parts (the Fig. 5 structured
protocol in examples/, the real compiler and simulator, the real run store); only
the pass/fail flag of the record is set by the test, so that this file checks the
web layer alone.  Runs made by the real loop are covered in test_api_translate.py.
"""

from __future__ import annotations

import json

import pytest

from plateflow.compile import compile_protocol
from plateflow.loop.record import AttemptRecord, RunRecord, outcome_name, sha256_text
from plateflow.model.layout_io import read_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate
from plateflow.store import RunStore
from plateflow.validate.findings import Finding, Location

TEXT = "Wash 4 times with 300 µL. Add 100 µL <b>detection</b> antibody to each well.\n"


@pytest.fixture
def make_run(repo, store_path):
    protocol = StructuredProtocol.model_validate_json(
        (repo / "examples" / "fig5_structured.json").read_text(encoding="utf-8"))
    layout = read_layout(repo / "examples" / "fig5_layout.csv")
    platform = load_platform("bioforge")
    sequence = compile_protocol(protocol, layout, platform)
    simulation = simulate(sequence, platform)
    store = RunStore(store_path)

    def make(run_id: str, passed: bool, warnings: tuple[str, ...] = ()) -> RunRecord:
        findings = [Finding(criterion="parameter_accuracy", severity="warning", message=w,
                            check="source.unused_quantity", location=Location(step=1, line=1))
                    for w in warnings]
        attempt = AttemptRecord(number=1, passed=passed, protocol=protocol, sequence=sequence,
                                simulation=simulation, findings=findings,
                                failed_stage=None if passed else "validate")
        record = RunRecord(id=run_id, protocol_text=TEXT, protocol_sha256=sha256_text(TEXT),
                           layout=layout, platform="bioforge", parser="rules",
                           validator="rules", attempts=[attempt], passed=passed,
                           outcome=outcome_name(1 if passed else None),
                           protocol_name="fig5 example")
        store.save_run(record)
        store.save_attempt(record.id, attempt)
        return record

    return make


def test_history_lists_runs_newest_first(client, make_run):
    make_run("20261213-100000-aaaaaa", passed=True)
    make_run("20261213-110000-bbbbbb", passed=False)
    runs = client.get("/api/runs").json()["runs"]
    assert [r["run_id"] for r in runs] == ["20261213-110000-bbbbbb", "20261213-100000-aaaaaa"]
    assert {r["outcome"] for r in runs} == {"1st pass", "final fail"}


def test_review_has_steps_commands_with_rules_bom_time_and_deck(client, make_run):
    make_run("run-passed", passed=True)
    view = client.get("/api/runs/run-passed").json()
    assert view["passed"] and view["verdict"]["ok"] and view["verdict"]["rejection"] is None
    assert [s["op"] for s in view["steps"]][:3] == ["remove", "wash", "dispense"]
    wash = view["steps"][1]
    assert wash["params"]["repeats"] == "4"
    assert any(c["rule"].startswith("2.3") for c in wash["commands"])
    assert wash["rules"] and all(rule in {c["rule"] for c in wash["commands"]}
                                 for rule in wash["rules"])  # Fig. 5's rule table, per step
    total = sum(len(s["commands"]) for s in view["steps"]) + len(view["other_commands"])
    assert total == view["command_count"] > 0
    assert view["estimated_time_s"] > 0 and view["bom"]["tips"] > 0
    loads = {r["position"]: r for r in view["bom"]["reservoirs"]}
    assert loads[1]["volume_ul"] == loads[1]["drawn_ul"] + loads[1]["dead_ul"]
    slots = {s["fixture"] for d in view["deck"]["decks"] for s in d["slots"]}
    assert {"Sample Plate", "Reagent Reservoir", "Microplate Reader"} <= slots
    reservoir = {p["position"]: p["liquid"] for p in view["deck"]["reservoir"]["positions"]}
    assert reservoir[1] == loads[1]["liquid"]
    assert sorted(reservoir) == list(range(1, 16))  # the troughs; the tubes are their own block
    rack = view["deck"]["samples"]
    assert (rack["slot"], rack["rows"], rack["columns"]) == (10, 8, 12)
    assert [p["place"] for p in rack["positions"][:2]] == ["source plate A1", "source plate A2"]
    assert loads[1]["place"] == "trough 1"


def approve(client, path_id: str, by: str = "Dr. Kim", **changes):
    """Approve as the page does: with the run id and the digest the review showed."""
    view = client.get(f"/api/runs/{path_id}").json()
    body = {"by": by, "run_id": view["run_id"], "digest": view["digest"],
            "acknowledged": view["verification"]["to_acknowledge"], **changes}
    return client.post(f"/api/runs/{path_id}/approve", json=body)


def test_approve_records_who_when_outcome_and_digest_only_for_a_passed_run(
        client, make_run, store_path):
    make_run("run-ok", passed=True)
    make_run("run-bad", passed=False)
    refused = approve(client, "run-bad")
    assert refused.status_code == 409
    assert "REFUSED" in refused.json()["error"]["message"]
    assert approve(client, "run-ok", by="").status_code == 422
    approved = approve(client, "run-ok").json()
    assert approved["approval"]["by"] == "Dr. Kim" and approved["approval"]["at"]
    stored = RunStore(store_path).approvals("run-ok")
    assert [(a.approver, a.decision) for a in stored] == [("Dr. Kim", "approved")]
    assert RunStore(store_path).approvals("run-bad") == []
    [detail] = approved["approvals"]
    assert detail["outcome"] == "verified" and detail["digest"] == approved["digest"]
    assert detail["by"] == "Dr. Kim" and detail["at"] == stored[0].approved_at


def test_the_digest_is_the_sha256_of_commands_json_as_written(client, make_run, tmp_path):
    import hashlib

    from plateflow.loop.outputs import write_outputs

    record = make_run("run-ok", passed=True)
    digest = client.get("/api/runs/run-ok").json()["digest"]
    written = {p.name: p for p in write_outputs(record, tmp_path).files}
    assert digest == hashlib.sha256(written["commands.json"].read_bytes()).hexdigest()
    assert client.get("/api/runs/run-ok").json()["digest"] == digest  # kept, not recomputed


@pytest.mark.parametrize("change", [
    {"run_id": "run-other"},            # the page showed another run
    {"digest": "0" * 64},               # the page showed another plan
    {"digest": "f" * 64, "run_id": "run-ok"},
])
def test_an_approval_for_another_run_or_plan_is_refused(client, make_run, store_path, change):
    make_run("run-ok", passed=True)
    make_run("run-other", passed=True)
    refused = approve(client, "run-ok", **change)
    assert refused.status_code == 409
    assert "reload the review" in refused.json()["error"]["message"]
    assert RunStore(store_path).approvals("run-ok") == []


def test_a_needs_review_run_is_approved_only_with_each_warning_acknowledged(
        client, make_run, store_path):
    make_run("run-warn", passed=True, warnings=("the 37 C is not used", "no shaking read"))
    view = client.get("/api/runs/run-warn").json()
    assert view["verification"]["outcome"] == "needs_review"
    assert len(view["verification"]["to_acknowledge"]) == 2
    assert not view["releasable"] and not any(d["verified"] for d in view["downloads"])
    some = approve(client, "run-warn", acknowledged=view["verification"]["to_acknowledge"][:1])
    assert some.status_code == 409 and "1 not acknowledged" in some.json()["error"]["message"]
    assert RunStore(store_path).approvals("run-warn") == []
    approved = approve(client, "run-warn").json()
    [detail] = approved["approvals"]
    assert detail["outcome"] == "needs_review"
    assert detail["acknowledged"] == view["verification"]["to_acknowledge"]
    assert approved["releasable"] and all(d["verified"] for d in approved["downloads"])
    assert client.get("/api/runs/run-warn/download/robot-opentrons-ot2.py").status_code == 200
    report = client.get("/api/runs/run-warn/download/report.md").text
    assert "acknowledging 2 warning(s)" in report and approved["digest"] in report


def test_downloads_are_verified_only_for_a_passed_run(client, make_run):
    make_run("run-ok", passed=True)
    make_run("run-bad", passed=False)
    good = client.get("/api/runs/run-ok").json()["downloads"]
    bad = client.get("/api/runs/run-bad").json()["downloads"]
    assert all(d["verified"] and "-verified" in d["filename"] for d in good)
    assert all(not d["verified"] and "UNVERIFIED" in d["filename"] for d in bad)
    assert not any("verified" in d["filename"].replace("UNVERIFIED", "") for d in bad)

    commands = client.get("/api/runs/run-ok/download/commands.json")
    assert commands.status_code == 200
    assert "verified.json" in commands.headers["content-disposition"]
    assert len(json.loads(commands.text)["commands"]) > 0
    draft = client.get("/api/runs/run-bad/download/commands.txt")
    assert "UNVERIFIED" in draft.headers["content-disposition"]
    assert "NOT VERIFIED" in draft.text.splitlines()[0]
    report = client.get("/api/runs/run-bad/download/report.md").text
    assert report.startswith("# plateflow run run-bad: NOT VERIFIED")
    assert client.get("/api/runs/run-bad/download/robot-opentrons-ot2.py").status_code == 409
    assert not any(d["name"].startswith("robot-") for d in bad)


def test_a_verified_run_downloads_as_an_opentrons_script(client, make_run):
    make_run("run-ok", passed=True)
    names = [d["name"] for d in client.get("/api/runs/run-ok").json()["downloads"]]
    assert "robot-opentrons-ot2.py" in names
    script = client.get("/api/runs/run-ok/download/robot-opentrons-ot2.py")
    assert script.status_code == 200
    assert "run-ok-opentrons-ot2-verified.py" in script.headers["content-disposition"]
    compile(script.text, "protocol.py", "exec")  # a Python file, not an error page
    assert "from opentrons import protocol_api" in script.text
    assert client.get("/api/runs/run-ok/download/robot-nowhere.py").status_code == 404
    assert client.get("/api/runs/run-ok/download/nothing.bin").status_code == 404


def test_unknown_run_is_a_clear_error(client):
    response = client.get("/api/runs/does-not-exist")
    assert response.status_code == 422
    assert "no run" in response.json()["error"]["message"]


def test_a_wells_history_lists_what_it_receives_step_by_step(client, make_run):
    make_run("run-wells", passed=True)
    well = client.get("/api/runs/run-wells/wells/a01").json()  # any spelling of the name
    assert well["well"] == "A1" and well["role"] == "calibrant" and well["level"] == 1
    moves = well["movements"]
    assert moves[0]["step"] is None and moves[0]["liquid"] == "previous solution"  # preloaded
    steps = [m["step"] for m in moves[1:]]
    assert steps == sorted(steps)  # run order
    washes = [m for m in moves if m["op"] == "wash" and m["kind"] == "add"]
    assert washes and washes[0]["times"] == 4 and washes[0]["volume_ul"] == 4 * 300
    antibody = [m for m in moves if m["liquid"] == "Detection Antibody"]
    assert antibody and antibody[0]["kind"] == "add" and antibody[0]["step"] == 3
    assert well["contents"] and well["final_volume_ul"] == sum(well["contents"].values())
    assert not any(m["by_hand"] for m in moves)


def test_a_well_off_the_plate_or_unused_says_so(client, make_run):
    make_run("run-wells", passed=True)
    off = client.get("/api/runs/run-wells/wells/Q40")
    assert off.status_code == 422 and "unknown well Q40" in off.json()["error"]["message"]
    unused = client.get("/api/runs/run-wells/wells/H12").json()
    assert unused["role"] == "empty" and unused["movements"] == []
