"""Numbered schema migrations of the run store, for SQLite and PostgreSQL alike.

Each :class:`Migration` has a number, a name and a function that changes the
schema through a :class:`~plateflow.store.backend.Connection` (portable SQL; DDL via
``db.script``, which spells it for the database).  :func:`migrate` applies the ones
a database lacks, in order, each in its own transaction together with its row in
``schema_migrations`` (version, name, applied_at): a migration that fails leaves
the store as it was.  On PostgreSQL an advisory lock makes server processes that
open the store at once apply each migration exactly once; on SQLite the write lock
(``BEGIN IMMEDIATE``) does the same.

Why not Alembic: the store is raw SQL over two drivers without SQLAlchemy; Alembic
would bring SQLAlchemy for a handful of ``CREATE``/``ALTER`` statements.  This runner
is the same idea (ordered, recorded, transactional, refuses a newer database).

A store made before migrations existed (``meta.schema = 1``, no
``schema_migrations``) is upgraded in place: migration 1 is the original schema,
written so that it only adds what an old store lacks.

Adding a migration: append ``Migration(N + 1, "what it does", function)`` below.
Never edit or renumber one that has shipped.  Other modules' tables (accounts,
audit) are migrations here too, so that one version number describes a store.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from plateflow.loop.record import now_iso
from plateflow.store import liveness
from plateflow.store.backend import Connection, StoreError, StoreTarget, connect, transaction
from plateflow.store.schema import ADDED_COLUMNS, DDL

MIGRATIONS_TABLE = """
CREATE TABLE IF NOT EXISTS schema_migrations (
    version    INTEGER PRIMARY KEY,
    name       TEXT NOT NULL,
    applied_at TEXT NOT NULL
)
"""

_PG_LOCK = 5_148_260_417  # any constant: the advisory lock the migrating processes share


@dataclass(frozen=True)
class Migration:
    number: int
    name: str
    apply: Callable[[Connection], None]


def columns(db: Connection, table: str) -> set[str]:
    """The column names of ``table`` (empty if it does not exist)."""
    if db.dialect == "sqlite":
        return {row[1] for row in db.execute(f"PRAGMA table_info({table})")}
    rows = db.execute("SELECT column_name FROM information_schema.columns "
                      "WHERE table_schema = current_schema() AND table_name = ?", (table,))
    return {row[0] for row in rows}


def add_column(db: Connection, table: str, column: str, kind: str) -> None:
    """``ALTER TABLE ... ADD COLUMN`` unless the column is there already."""
    if column not in columns(db, table):
        db.script(f"ALTER TABLE {table} ADD COLUMN {column} {kind}")


def _baseline(db: Connection) -> None:
    db.script(DDL)
    for table, column, kind in ADDED_COLUMNS:
        add_column(db, table, column, kind)
    db.script(liveness.DDL)


def _jobs_shared(db: Connection) -> None:
    # Any server process answers a poll from the row: the result and events live
    # there, and a cancel asked of another process reaches the one running the job.
    add_column(db, "jobs", "result_json", "TEXT")
    add_column(db, "jobs", "events_json", "TEXT NOT NULL DEFAULT '[]'")
    add_column(db, "jobs", "cancel_requested", "INTEGER NOT NULL DEFAULT 0")


def _jobs_payload(db: Connection) -> None:
    # A queued job keeps its request, so another server process can start it when the
    # one that admitted it stops (see plateflow.store.queue).
    add_column(db, "jobs", "payload_json", "TEXT")


def _accounts(db: Connection) -> None:
    from plateflow.store.accounts import create_tables

    create_tables(db)  # users, sessions, API tokens, settings, audit trail, sign-offs


def _templates(db: Connection) -> None:
    from plateflow.store.templates import create_tables

    create_tables(db)  # named protocol + layout templates of the web page


MIGRATIONS: tuple[Migration, ...] = (
    Migration(1, "runs, attempts, artifacts, approvals, run owners and web jobs", _baseline),
    Migration(2, "web jobs keep their result, events and cancel request", _jobs_shared),
    Migration(3, "queued web jobs keep their request", _jobs_payload),
    Migration(4, "accounts, sessions, API tokens, audit trail and sign-offs", _accounts),
    Migration(5, "named protocol and layout templates", _templates),
)
LATEST = MIGRATIONS[-1].number


def applied(db: Connection) -> dict[int, str]:
    """version -> name of the migrations recorded in the store."""
    if "version" not in columns(db, "schema_migrations"):
        return {}
    return {int(v): n for v, n in db.execute("SELECT version, name FROM schema_migrations")}


def _check_not_newer(done: dict[int, str], where: str) -> None:
    newer = sorted(v for v in done if v > LATEST)
    if newer:
        raise StoreError(f"run store {where} has schema {max(newer)}, newer than this "
                         f"plateflow ({LATEST}): upgrade plateflow")


def migrate(target: StoreTarget) -> list[int]:
    """Bring the store to :data:`LATEST`; the numbers applied now (often none)."""
    with connect(target) as db:
        done = applied(db)
    _check_not_newer(done, target.display)
    if all(m.number in done for m in MIGRATIONS):
        return []
    ran: list[int] = []
    for migration in MIGRATIONS:
        with transaction(target) as db:
            if db.dialect == "postgresql":
                db.execute("SELECT pg_advisory_xact_lock(?)", (_PG_LOCK,))
            db.script(MIGRATIONS_TABLE)
            done = applied(db)  # again, under the lock: another process may have run it
            _check_not_newer(done, target.display)
            if migration.number in done:
                continue
            migration.apply(db)
            db.execute("INSERT INTO schema_migrations (version, name, applied_at) "
                       "VALUES (?, ?, ?)", (migration.number, migration.name, now_iso()))
            # meta.schema is what plateflow before migrations reads: it refuses a newer store.
            db.execute("INSERT INTO meta (key, value) VALUES ('schema', ?) ON CONFLICT (key) "
                       "DO UPDATE SET value = excluded.value", (str(migration.number),))
            ran.append(migration.number)
    return ran
