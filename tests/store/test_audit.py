"""The audit trail and the sign-offs in the run store: append-only, chained, portable SQL."""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.errors import InputError
from plateflow.store import RunStore, accounts, audit


@pytest.fixture
def store(store_url: str) -> RunStore:
    """A fresh store on each database (SQLite, then PostgreSQL where one is given)."""
    return RunStore(store_url)


def test_each_kind_is_recorded_with_actor_time_object_and_detail(store):
    for number, kind in enumerate(audit.KINDS):
        audit.record(store, kind, f"user{number}", f"run-{number}", f"detail {kind}", "10.0.0.1")
    rows = audit.events(store)
    assert [e.kind for e in rows] == list(audit.KINDS)
    assert [e.seq for e in rows] == list(range(1, len(audit.KINDS) + 1))
    for number, event in enumerate(rows):
        assert (event.actor, event.object, event.detail, event.client) == (
            f"user{number}", f"run-{number}", f"detail {event.kind}", "10.0.0.1")
        assert re.match(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{6}\+00:00$", event.at)
    assert [e.kind for e in audit.events(store, obj="run-3")] == [audit.KINDS[3]]
    assert audit.verify_chain(store) == []


def test_an_unknown_kind_is_refused(store):
    with pytest.raises(InputError, match="not one of"):
        audit.record(store, "delete_everything", "eve")
    assert audit.events(store) == []


def test_an_edit_behind_plateflows_back_breaks_the_chain(store):
    for kind in ("login", "translate", "approve", "logout"):
        audit.record(store, kind, "ann", "run-1")
    with store.write() as db:
        db.execute("UPDATE audit_events SET actor = 'mallory' WHERE seq = 3")
    assert audit.verify_chain(store) == [3]
    with store.write() as db:
        db.execute("DELETE FROM audit_events WHERE seq = 2")
    assert 3 in audit.verify_chain(store)


def test_the_module_offers_no_way_to_change_an_event():
    source = Path(audit.__file__).read_text(encoding="utf-8")
    assert not re.search(r"\b(UPDATE|DELETE)\b", source)


def test_the_sql_is_portable(store):
    # The PostgreSQL store shares these statements: no AUTOINCREMENT, no SQLite-only syntax.
    statements = " ".join((*accounts.DDL, *accounts.AUDIT_DDL))
    assert "AUTOINCREMENT" not in statements and "PRAGMA" not in statements
    for source in (accounts.__file__, audit.__file__):
        text = Path(source).read_text(encoding="utf-8")
        assert "INSERT OR" not in text and ":name" not in text and "executescript" not in text


def test_csv_has_a_header_and_defuses_formulas(store):
    audit.record(store, "login_failed", "=HYPERLINK(\"x\")", "", "+1 wrong, \"quoted\"")
    rows = list(csv.DictReader(io.StringIO(audit.to_csv(audit.events(store)))))
    assert rows[0]["actor"] == "'=HYPERLINK(\"x\")"
    assert rows[0]["detail"] == "'+1 wrong, \"quoted\""
    assert list(rows[0]) == list(audit.COLUMNS)


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.tuples(st.sampled_from(audit.KINDS), st.text(max_size=20),
                          st.text(max_size=40)), min_size=1, max_size=12))
def test_any_sequence_of_events_reads_back_in_order_with_an_intact_chain(tmp_path_factory,
                                                                         items):
    store = RunStore(tmp_path_factory.mktemp("audit") / "runs.sqlite")
    for kind, actor, detail in items:
        audit.record(store, kind, actor, "obj", detail)
    rows = audit.events(store)
    assert [(e.kind, e.actor, e.detail) for e in rows] == [
        (k, a, d[:2000]) for k, a, d in items]
    assert audit.verify_chain(store) == []


def test_limit_keeps_the_newest(store):
    for number in range(5):
        audit.record(store, "download", "ann", f"run-{number}")
    assert [e.object for e in audit.events(store, limit=2)] == ["run-3", "run-4"]


def test_run_author_is_the_first_translate_or_edit(store):
    assert audit.run_author(store, "run-1") is None
    audit.record(store, "approve", "rex", "run-1")
    audit.record(store, "edit", "ann", "run-1")
    audit.record(store, "translate", "bob", "run-1")
    assert audit.run_author(store, "run-1") == "ann"


def test_signoffs_are_appended_and_a_revocation_names_the_live_approval(store):
    first = audit.sign(store, "run-1", "approved", "rex", role="reviewer", authenticated=True,
                       digest="d" * 64, outcome="verified")
    assert audit.live_approval(store, "run-1") == first
    with pytest.raises(InputError, match="needs a reason"):
        audit.sign(store, "run-1", "revoked", "rae", revokes=first.id)
    with pytest.raises(InputError, match="no live approval"):
        audit.sign(store, "run-1", "revoked", "rae", reason="x", revokes="not-an-id")
    gone = audit.sign(store, "run-1", "revoked", "rae", reason="wrong lot", revokes=first.id)
    assert audit.live_approval(store, "run-1") is None
    with pytest.raises(InputError, match="no live approval"):
        audit.sign(store, "run-1", "revoked", "rae", reason="twice", revokes=first.id)
    assert [s.id for s in audit.signoffs(store, "run-1")] == [first.id, gone.id]
    assert audit.signoffs(store, "run-2") == []
    with pytest.raises(InputError, match="needs a reason"):
        audit.sign(store, "run-1", "rejected", "rex")


def test_reopening_the_store_keeps_the_trail_and_goes_on_with_the_chain(store, store_url):
    audit.record(store, "translate", "ann", "run-9")
    again = RunStore(store_url)
    audit.record(again, "approve", "rex", "run-9")
    assert [(e.seq, e.kind) for e in audit.events(again)] == [(1, "translate"), (2, "approve")]
    assert audit.verify_chain(again) == []
