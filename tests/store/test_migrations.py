"""Numbered migrations: an old SQLite store upgrades in place; newer stores are refused;
a failed migration changes nothing; processes opening a store at once migrate it once."""

from __future__ import annotations

import multiprocessing
import sqlite3
from pathlib import Path

import pytest

from plateflow.store import RunStore, StoreError, migrations
from plateflow.store.backend import parse_store_url
from plateflow.store.migrations import LATEST, MIGRATIONS, Migration

OLD_DUMP = Path(__file__).parent / "data" / "store_v1.sql"


def _old_store(path: Path, *, without_verification: bool = False) -> Path:
    """A store as plateflow made it before migrations (optionally before runs.verification)."""
    with sqlite3.connect(path) as db:
        db.executescript(OLD_DUMP.read_text(encoding="utf-8"))
        if without_verification:
            db.execute("ALTER TABLE runs DROP COLUMN verification")
    return path


def _versions(store: RunStore) -> list[int]:
    with store.connect() as db:
        return [r[0] for r in db.execute("SELECT version FROM schema_migrations ORDER BY 1")]


@pytest.mark.parametrize("without_verification", [False, True])
def test_an_old_sqlite_store_upgrades_in_place(tmp_path: Path, without_verification) -> None:
    path = _old_store(tmp_path / "old.sqlite", without_verification=without_verification)
    store = RunStore(path)
    assert _versions(store) == [m.number for m in MIGRATIONS]
    with store.connect() as db:
        meta = db.execute("SELECT value FROM meta WHERE key = 'schema'").fetchone()[0]
        cols = migrations.columns(db, "jobs") | migrations.columns(db, "runs")
    assert meta == str(LATEST)
    assert {"result_json", "events_json", "cancel_requested", "verification"} <= cols
    # what the old code stored reads back through the new code
    assert store.get_run("20260101-000000-oldrun").passed
    assert [a.approver for a in store.approvals("20260101-000000-oldrun")] == ["A. Reviewer"]
    assert store.artifacts("20260101-000000-oldrun", "analysis")[0].data == {"od": [0.1, 0.25]}
    job = store.get_job("job000000001")
    assert (job["status"], job["events"], job["result"]) == ("done", [], None)
    assert sorted(r.id for r in store.list_runs()) == ["20260101-000000-oldrun",
                                                       "20260102-000000-oldfail"]
    assert migrations.migrate(store.target) == []  # a second open applies nothing


def test_a_fresh_store_records_every_migration(store_url: str) -> None:
    store = RunStore(store_url)
    with store.connect() as db:
        rows = db.execute("SELECT version, name, applied_at FROM schema_migrations "
                          "ORDER BY version").fetchall()
    assert [(r[0], r[1]) for r in rows] == [(m.number, m.name) for m in MIGRATIONS]
    assert all(r[2] for r in rows)
    assert [m.number for m in MIGRATIONS] == list(range(1, LATEST + 1))  # no gap, in order


def test_a_store_of_a_newer_plateflow_is_refused(store_url: str) -> None:
    store = RunStore(store_url)
    with store.write() as db:
        db.execute("INSERT INTO schema_migrations (version, name, applied_at) "
                   "VALUES (?, ?, ?)", (LATEST + 7, "from the future", "2027-01-01"))
    with pytest.raises(StoreError, match=f"schema {LATEST + 7}, newer than this plateflow "
                       f"\\({LATEST}\\): upgrade plateflow"):
        RunStore(store_url)


def test_a_failing_migration_leaves_the_store_as_it_was(store_url, monkeypatch) -> None:
    RunStore(store_url)

    def half_done(db) -> None:
        db.script("CREATE TABLE half_done (id INTEGER PRIMARY KEY AUTOINCREMENT)")
        db.execute("INSERT INTO no_such_table (x) VALUES (?)", (1,))

    monkeypatch.setattr(migrations, "MIGRATIONS",
                        (*MIGRATIONS, Migration(LATEST + 1, "broken", half_done)))
    monkeypatch.setattr(migrations, "LATEST", LATEST + 1)
    with pytest.raises(StoreError, match="cannot open the run store"):
        RunStore(store_url)
    monkeypatch.undo()
    store = RunStore(store_url)
    assert _versions(store) == list(range(1, LATEST + 1))
    with store.connect() as db:
        assert "id" not in migrations.columns(db, "half_done")


def _open(url: str) -> None:
    RunStore(url)


def test_processes_opening_a_new_store_at_once_migrate_it_once(store_url: str) -> None:
    context = multiprocessing.get_context("spawn")
    with context.Pool(4) as pool:
        pool.map(_open, [store_url] * 8)
    store = RunStore(store_url)
    assert _versions(store) == list(range(1, LATEST + 1))


def test_an_old_store_url_in_sqlite_form_is_the_same_file(tmp_path: Path) -> None:
    path = _old_store(tmp_path / "old.sqlite")
    store = RunStore(f"sqlite://{path}")
    assert store.path == path and parse_store_url(f"sqlite://{path}").path == path
    record = store.get_run("20260102-000000-oldfail")
    # saved unfinished by a process long gone: the upgraded store marks it as any store would
    assert (record.passed, len(record.attempts), record.outcome) == (False, 2, "interrupted")
