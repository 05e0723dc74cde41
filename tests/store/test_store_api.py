"""The run store's API on SQLite and on PostgreSQL: the same calls, the same answers."""

from __future__ import annotations

import pytest
from records import make_record, save

from plateflow.errors import InputError
from plateflow.store import RunStore, StoreError


def test_a_run_round_trips_with_its_attempts(store_url: str) -> None:
    store = RunStore(store_url)
    record = make_record("20260301-101500-roundt", passed=False, attempts=3)
    save(store, record)
    back = store.get_run("20260301-101500-roundt")
    assert back == record
    assert [a.number for a in back.attempts] == [1, 2, 3]
    assert back.attempts[1].findings[0].location.step == 2


def test_saving_again_updates_the_run_and_its_attempt(store_url: str) -> None:
    store = RunStore(store_url)
    record = make_record("20260301-101500-update", passed=False)
    save(store, record)
    record.attempts[0].error = "the parser timed out"
    record.outcome, record.error = "final fail", "the parser timed out"
    save(store, record)
    back = store.get_run(record.id)
    assert back.attempts[0].error == "the parser timed out" and len(back.attempts) == 1
    assert [r.error for r in store.list_runs()] == ["the parser timed out"]


def test_a_cost_keeps_its_precision(store_url: str) -> None:
    # PostgreSQL's REAL is 4 bytes; the store must keep a cost to the fraction of a cent.
    store = RunStore(store_url)
    record = make_record("20260301-101500-costly")
    record.attempts[0].cost_usd = 0.0123456789
    save(store, record)
    with store.connect() as db:
        (cost,) = db.execute("SELECT cost_usd FROM attempts WHERE run_id = ?",
                             (record.id,)).fetchone()
    assert cost == pytest.approx(0.0123456789, rel=1e-12)


def test_list_filters_and_orders_newest_first(store_url: str) -> None:
    store = RunStore(store_url)
    for i, passed in enumerate([True, False, True, False]):
        record = make_record(f"2026030{i + 1}-000000-list{i:02d}", passed=passed)
        record.created_at = f"2026-03-0{i + 1}T00:00:00+00:00"
        save(store, record)
    ids = [r.id for r in store.list_runs()]
    assert ids == sorted(ids, reverse=True) and len(ids) == 4
    assert [r.passed for r in store.list_runs(passed=True)] == [True, True]
    assert [r.outcome for r in store.list_runs(outcome="final fail", limit=1)] == ["final fail"]
    sha = store.get_run(ids[0]).protocol_sha256
    assert [r.id for r in store.list_runs(protocol_sha256=sha[:10])] == [ids[0]]
    assert store.list_runs(parser="openai:gpt-x") == []


@pytest.mark.parametrize("wild", ["2026%", "2026_", "20260401-0_"])
def test_a_prefix_with_like_wildcards_is_literal(store_url: str, wild: str) -> None:
    store = RunStore(store_url)
    save(store, make_record("20260401-000000-prefix"))
    with pytest.raises(InputError, match="no run"):
        store.get_run(wild)
    assert store.resolve_id("20260401-0") == "20260401-000000-prefix"


def test_an_ambiguous_prefix_asks_for_more(store_url: str) -> None:
    store = RunStore(store_url)
    save(store, make_record("20260402-000000-aaaaaa"))
    save(store, make_record("20260402-000000-aaaabb"))
    with pytest.raises(InputError, match="ambiguous"):
        store.get_run("20260402-000000-aaaa")
    assert store.get_run("20260402-000000-aaaab").id == "20260402-000000-aaaabb"


def test_artifacts_get_increasing_ids_and_filter_by_name(store_url: str) -> None:
    store = RunStore(store_url)
    save(store, make_record("20260403-000000-artifa"))
    first = store.attach("20260403-000000", "analysis", {"od450": [0.12, 0.5]})
    second = store.attach("20260403-000000", "plan_digest", {"sha256": "ab" * 32},
                          created_by="web", attempt=1)
    assert 0 < first < second
    (digest,) = store.artifacts("20260403-000000-artifa", "plan_digest")
    assert (digest.id, digest.attempt, digest.created_by) == (second, 1, "web")
    assert [a.name for a in store.artifacts("20260403-000000-artifa")] == \
        ["analysis", "plan_digest"]
    with pytest.raises(InputError, match="not JSON-serializable"):
        store.attach("20260403-000000-artifa", "bad", {1, 2})


def test_approvals_only_for_verified_runs(store_url: str) -> None:
    store = RunStore(store_url)
    save(store, make_record("20260404-000000-goodrn"))
    save(store, make_record("20260404-000000-badrun", passed=False))
    approval = store.approve("20260404-000000-good", "  R. Lopez ", note="plate map checked")
    assert approval.id > 0 and approval.approver == "R. Lopez"
    with pytest.raises(InputError, match="did not pass validation"):
        store.approve("20260404-000000-badrun", "R. Lopez")
    rejected = store.approve("20260404-000000-badrun", "R. Lopez", decision="rejected",
                             note="wrong diluent")
    assert store.approvals("20260404-000000-badrun") == [rejected]
    with pytest.raises(InputError, match="approver's name"):
        store.approve("20260404-000000-goodrn", "   ")
    summary = {r.id: r.approved for r in store.list_runs()}
    assert summary == {"20260404-000000-goodrn": True, "20260404-000000-badrun": False}


def test_deleting_a_run_deletes_what_hangs_on_it(store_url: str) -> None:
    store = RunStore(store_url)
    record = make_record("20260405-000000-delete", attempts=2)
    save(store, record)
    store.attach(record.id, "analysis", {"x": 1})
    store.approve(record.id, "R. Lopez")
    store.delete_run("20260405-000000-del")
    with store.connect() as db:
        left = [db.execute(f"SELECT COUNT(*) FROM {t}").fetchone()[0]
                for t in ("runs", "attempts", "artifacts", "approvals")]
    assert left == [0, 0, 0, 0]


def test_text_with_quotes_percent_and_question_marks_is_stored_as_given(store_url) -> None:
    store = RunStore(store_url)
    text = "Add 10% (v/v) 'stop' solution?  Then read at 450 nm; 100 % done? ''%s'' \\ ?"
    record = make_record("20260406-000000-quotes", text=text)
    save(store, record)
    assert store.get_run(record.id).protocol_text == text


def test_the_connection_contract(store_url: str) -> None:
    """What other modules (accounts, audit) rely on: ``?`` placeholders, transactions."""
    store = RunStore(store_url)
    with store.write() as db:
        db.script("CREATE TABLE IF NOT EXISTS notes (id INTEGER PRIMARY KEY AUTOINCREMENT, "
                  "body TEXT NOT NULL, score REAL)")
        first = db.insert_id("INSERT INTO notes (body, score) VALUES (?, ?)", ("50% ok?", 0.5))
        second = db.insert_id("INSERT INTO notes (body) VALUES (?)", ("it's fine",))
    assert second > first > 0
    with pytest.raises(RuntimeError), store.write() as db:
        db.execute("INSERT INTO notes (body) VALUES (?)", ("rolled back",))
        raise RuntimeError("a failure inside the transaction")
    with store.connect() as db:
        rows = db.execute("SELECT body, score FROM notes WHERE body LIKE ? ORDER BY id",
                          ("%",)).fetchall()
        assert [tuple(r) for r in rows] == [("50% ok?", 0.5), ("it's fine", None)]
        assert db.dialect == ("sqlite" if "://" not in store_url else "postgresql")
        assert tuple(db.execute("SELECT '50% ?', 100 % 7").fetchone()) == ("50% ?", 2)
    with pytest.raises(StoreError, match="cannot write the run store"), store.write() as db:
        db.execute("INSERT INTO notes (body) VALUES (?)", (None,))  # NOT NULL


def test_jobs_keep_result_events_and_cancel_flag(store_url: str) -> None:
    store = RunStore(store_url)
    fields = dict(job_id="job-abc", kind="translate", client="10.0.0.7",
                  created_at="2026-03-01T10:00:00+00:00", finished_at=None, run_id=None,
                  error=None)
    store.save_job(status="running", events=[{"attempt": 1, "passed": False}], **fields)
    assert store.request_cancel("job-abc") is True
    job = store.get_job("job-abc")
    assert job["cancel_requested"] and job["events"] == [{"attempt": 1, "passed": False}]
    store.save_job(**{**fields, "finished_at": "2026-03-01T10:00:09+00:00",
                      "run_id": "20260301-100000-jobrun"}, status="done",
                   result={"run_id": "20260301-100000-jobrun", "verified": True})
    job = store.get_job("job-abc")
    assert (job["status"], job["result"]["verified"], job["run_id"]) == \
        ("done", True, "20260301-100000-jobrun")
    assert store.request_cancel("job-abc") is False  # finished: nothing to cancel
    assert store.get_job("job-nope") is None


def test_an_unreachable_store_is_one_clear_error(tmp_path) -> None:
    pytest.importorskip("psycopg")
    with pytest.raises(StoreError, match=r"cannot open the run store postgresql://lab:\*\*\*@"
                       r"127\.0\.0\.1:9/nowhere.*check the server is running"):
        RunStore("postgresql://lab:secret@127.0.0.1:9/nowhere?connect_timeout=2")
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(StoreError, match="writable folder"):
        RunStore(blocker / "runs.sqlite")
