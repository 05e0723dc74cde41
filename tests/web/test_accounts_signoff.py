"""Signed approvals on a shared server and the audit trail each action leaves."""

from __future__ import annotations

import csv
import io
import time

import pytest

pytest.importorskip("argon2")

from accounts_fixtures import FAST_HASH, add_accounts, approve, csrf, login, make_run  # noqa: E402

from plateflow.store import RunStore, accounts, audit  # noqa: E402


@pytest.fixture(autouse=True)
def fast_hashes(monkeypatch):
    monkeypatch.setattr(accounts, "HASHER_OPTIONS", FAST_HASH)


@pytest.fixture
def shared(store_path):
    from fastapi.testclient import TestClient

    from plateflow.web.app import create_app

    store = RunStore(store_path)
    add_accounts(store)
    with TestClient(create_app(store_path=store_path, accounts=True)) as client:
        yield client, store


def test_a_reviewer_approves_and_the_approval_is_signed_by_the_account(shared):
    client, store = shared
    make_run(store, "run-a", "ann")
    login(client, "rex")
    done = approve(client, "run-a", by="Somebody Else")  # a typed name is ignored
    assert done.status_code == 200, done.text
    view = done.json()
    assert view["approval"]["by"] == "rex" and view["approval"]["authenticated"]
    (signed,) = audit.signoffs(store, "run-a")
    assert (signed.decision, signed.account, signed.role) == ("approved", "rex", "reviewer")
    assert signed.digest == view["digest"] and signed.outcome == "verified"
    assert view["author"] == "ann"
    listed = {r["run_id"]: r["approved"] for r in client.get("/api/runs").json()["runs"]}
    assert listed["run-a"] is True


def test_an_author_cannot_approve_anyones_run(shared):
    client, store = shared
    make_run(store, "run-other", "rae")
    make_run(store, "run-own", "ann")
    login(client, "ann")
    for run_id in ("run-other", "run-own"):
        refused = approve(client, run_id)
        assert refused.status_code == 403 and "needs the reviewer role" in refused.text
    assert audit.signoffs(store, "run-other") == []


def test_the_author_of_a_run_cannot_approve_it_unless_the_admin_allows(shared):
    client, store = shared
    make_run(store, "run-self", "rex")
    login(client, "rex")
    refused = approve(client, "run-self")
    assert refused.status_code == 403
    assert "rex made run run-self" in refused.json()["error"]["message"]
    login(client, "ada")
    assert client.post("/api/admin/settings", json={"self_approval": True},
                       headers=csrf(client)).json() == {"self_approval": True}
    login(client, "rex")
    assert approve(client, "run-self").status_code == 200
    assert [e.detail for e in audit.events(store, kind="settings")] == ["on"]


def test_an_approval_is_never_edited_only_revoked_by_a_later_record(shared):
    client, store = shared
    make_run(store, "run-r", "ann")
    login(client, "rex")
    assert approve(client, "run-r").status_code == 200
    again = approve(client, "run-r")
    assert again.status_code == 409 and "approved already" in again.text
    login(client, "rae")
    no_reason = client.post("/api/runs/run-r/revoke", json={"run_id": "run-r", "reason": " "},
                            headers=csrf(client))
    assert no_reason.status_code == 400
    revoked = client.post("/api/runs/run-r/revoke",
                          json={"run_id": "run-r", "reason": "wrong plate type loaded"},
                          headers=csrf(client))
    assert revoked.status_code == 200 and revoked.json()["approval"] is None
    first, second = audit.signoffs(store, "run-r")
    assert (first.decision, first.account) == ("approved", "rex")  # kept as it was
    assert (second.decision, second.account, second.revokes) == ("revoked", "rae", first.id)
    listed = {r["run_id"]: r["approved"] for r in client.get("/api/runs").json()["runs"]}
    assert listed["run-r"] is False
    assert client.post("/api/runs/run-r/revoke", json={"run_id": "run-r", "reason": "again"},
                       headers=csrf(client)).status_code == 409  # nothing live to revoke
    assert approve(client, "run-r").status_code == 200  # a new approval after the revocation
    assert audit.live_approval(store, "run-r").account == "rae"


def test_a_rejection_needs_a_reason_and_names_the_run_the_page_showed(shared):
    client, store = shared
    make_run(store, "run-x", "ann", passed=False)
    login(client, "rex")
    wrong_run = client.post("/api/runs/run-x/reject", json={"run_id": "run-y", "reason": "r"},
                            headers=csrf(client))
    assert wrong_run.status_code == 409
    done = client.post("/api/runs/run-x/reject",
                       json={"run_id": "run-x", "reason": "the wash volume is too low"},
                       headers=csrf(client))
    assert done.status_code == 200
    (signed,) = audit.signoffs(store, "run-x")
    assert signed.decision == "rejected" and signed.reason == "the wash volume is too low"


def _wait_for_job(client, job_id: str) -> dict:
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        snapshot = client.get(f"/api/jobs/{job_id}/wait", params={"timeout": 5}).json()
        if snapshot["status"] in ("done", "failed", "cancelled"):
            return snapshot
    pytest.fail("the translation job did not finish")


def test_every_action_leaves_its_audit_event(shared, repo):
    client, store = shared
    assert login(client, "ann", "wrong-password-1").status_code == 401
    login(client, "ann")
    text = (repo / "examples" / "elisa_kit_manual.txt").read_text(encoding="utf-8")
    started = client.post("/api/translate", json={"text": text}, headers=csrf(client))
    assert started.status_code == 202, started.text
    run_id = _wait_for_job(client, started.json()["id"])["run_id"]
    edited = client.post("/api/translate", json={"text": text, "edited_from": run_id},
                         headers=csrf(client))
    edit_id = _wait_for_job(client, edited.json()["id"])["run_id"]
    view = client.get(f"/api/runs/{run_id}").json()
    assert client.post("/api/logout", headers=csrf(client)).status_code == 200
    login(client, "rex")
    assert view["verification"]["outcome"] == "verified"  # the example kit manual passes
    assert approve(client, run_id).status_code == 200
    assert client.post(f"/api/runs/{run_id}/revoke", json={"run_id": run_id, "reason": "redo"},
                       headers=csrf(client)).status_code == 200
    assert client.get(f"/api/runs/{run_id}/download/robot-opentrons-ot2.py").status_code == 200
    assert client.post(f"/api/runs/{edit_id}/reject", json={"run_id": edit_id, "reason": "dup"},
                       headers=csrf(client)).status_code == 200
    assert client.get(f"/api/runs/{run_id}/download/commands.json").status_code == 200
    login(client, "ada")
    client.post("/api/admin/users", json={"name": "newbie", "password": "newbie-secret-1"},
                headers=csrf(client))
    client.post("/api/admin/users/newbie/token", json={}, headers=csrf(client))
    exported = client.get("/api/audit.csv")
    assert exported.status_code == 200 and exported.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(exported.text)))
    kinds = {r["kind"] for r in rows}
    expected = {"login_failed", "login", "translate", "edit", "logout", "approve", "revoke",
                "export", "reject", "download", "user_add", "token_add"}
    assert expected <= kinds, expected - kinds
    by_kind = {r["kind"]: r for r in rows}
    assert by_kind["translate"]["actor"] == "ann" and by_kind["translate"]["object"] == run_id
    assert by_kind["edit"]["object"] == edit_id and run_id in by_kind["edit"]["detail"]
    assert by_kind["login_failed"]["actor"] == "ann"
    assert by_kind["token_add"]["actor"] == "ada" and by_kind["token_add"]["object"] == "newbie"
    trail = client.get("/api/audit", params={"run": run_id}).json()
    assert trail["chain_intact"] and {e["object"] for e in trail["events"]} == {run_id}
    assert audit.verify_chain(store) == []


def test_runs_show_prints_the_runs_audit_events(shared, store_path):
    from typer.testing import CliRunner

    from plateflow.cli.main import app

    client, store = shared
    make_run(store, "run-show", "ann")
    login(client, "rex")
    assert approve(client, "run-show").status_code == 200
    shown = CliRunner().invoke(app, ["runs", "show", "run-show", "--store", str(store_path)])
    assert shown.exit_code == 0, shown.output
    assert "audit trail:" in shown.output
    assert "ann" in shown.output and "translate" in shown.output
    assert "sign-off" in shown.output and "approved by rex (signed in)" in shown.output
