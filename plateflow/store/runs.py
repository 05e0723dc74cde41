"""The SQLite run store: every translation run, its attempts, artifacts and approvals.

Safe for concurrent writers (the web app and an evaluation sweep write at once, from
threads or processes): the database runs in WAL mode, every operation opens its own
short-lived connection with a busy timeout, and each write is one ``BEGIN
IMMEDIATE`` transaction, so writers queue instead of failing.

Path, in order: the ``path`` argument (``--store PATH``), ``$PLATEFLOW_HOME/runs.sqlite``,
``~/.plateflow/runs.sqlite``.
"""

from __future__ import annotations

import json
import os
import sqlite3
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from plateflow.errors import InputError, PlateflowError
from plateflow.loop.record import AttemptRecord, RunRecord, now_iso
from plateflow.store import liveness
from plateflow.store.accounts import create_tables as create_account_tables
from plateflow.store.schema import ADDED_COLUMNS, DDL, SCHEMA_VERSION

BUSY_TIMEOUT_S = 30.0


class StoreError(PlateflowError):
    """The run store cannot be opened or written."""


def like_prefix(prefix: str) -> str:
    """A LIKE pattern matching values that start with ``prefix`` literally (ESCAPE '\\')."""
    escaped = prefix.replace("\\", "\\\\").replace("%", "\\%").replace("_", "\\_")
    return escaped + "%"


def default_store_path() -> Path:
    home = os.environ.get("PLATEFLOW_HOME")
    base = Path(home) if home else Path.home() / ".plateflow"
    return base / "runs.sqlite"


class RunSummary(BaseModel):
    """One line of ``plateflow runs list``."""

    model_config = ConfigDict(extra="forbid")

    id: str
    created_at: str
    protocol_name: str
    protocol_sha256: str
    parser: str
    validator: str
    mapping: str
    outcome: str | None
    passed: bool
    attempts_used: int
    error: str | None
    approved: bool = False
    verification: str | None = None


class Artifact(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: int
    run_id: str
    attempt: int | None
    name: str
    kind: str
    created_by: str
    created_at: str
    data: Any


class Approval(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: int
    run_id: str
    approver: str
    decision: Literal["approved", "rejected"]
    note: str
    approved_at: str


class RunStore:
    """Open (and create if needed) the store at ``path``."""

    def __init__(self, path: str | Path | None = None) -> None:
        self.path = Path(path) if path else default_store_path()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with self._connect() as db:
                db.execute("PRAGMA journal_mode=WAL")
                db.executescript(DDL)
                for table, column, kind in ADDED_COLUMNS:
                    have = {r[1] for r in db.execute(f"PRAGMA table_info({table})")}
                    if column not in have:
                        db.execute(f"ALTER TABLE {table} ADD COLUMN {column} {kind}")
                db.executescript(liveness.DDL)
                create_account_tables(db)  # users, sessions, tokens, audit, sign-offs
                db.execute("INSERT OR IGNORE INTO meta (key, value) VALUES ('schema', ?)",
                           (str(SCHEMA_VERSION),))
                found = db.execute("SELECT value FROM meta WHERE key='schema'").fetchone()[0]
            self.recover()  # runs and jobs a killed process left "running"
        except (OSError, sqlite3.Error) as exc:
            raise StoreError(
                f"cannot open the run store {self.path}: {exc} (pass --store PATH or set "
                "$PLATEFLOW_HOME to a writable folder)"
            ) from None
        if int(found) > SCHEMA_VERSION:
            raise StoreError(f"run store {self.path} has schema {found}, newer than this "
                             f"plateflow ({SCHEMA_VERSION}): upgrade plateflow")

    @contextmanager
    def _connect(self) -> Iterator[sqlite3.Connection]:
        db = sqlite3.connect(self.path, timeout=BUSY_TIMEOUT_S, isolation_level=None)
        try:
            db.execute(f"PRAGMA busy_timeout={int(BUSY_TIMEOUT_S * 1000)}")
            db.execute("PRAGMA foreign_keys=ON")
            yield db
        finally:
            db.close()

    @contextmanager
    def _write(self) -> Iterator[sqlite3.Connection]:
        try:
            with self._connect() as db:
                db.execute("BEGIN IMMEDIATE")
                try:
                    yield db
                except BaseException:
                    db.execute("ROLLBACK")
                    raise
                db.execute("COMMIT")
        except sqlite3.Error as exc:
            raise StoreError(f"cannot write the run store {self.path}: {exc}") from None

    def recover(self) -> list[str]:
        """Mark runs and web jobs whose process is gone as interrupted; the run ids.

        Runs on every open; the web app also calls it when a worker process ended.
        """
        with self._write() as db:
            liveness.mark_interrupted_jobs(db)
            return liveness.mark_interrupted_runs(db)

    def save_job(self, **fields: Any) -> None:
        """Record a web job's state (see :func:`plateflow.store.liveness.save_job`)."""
        with self._write() as db:
            liveness.save_job(db, **fields)

    def get_job(self, job_id: str) -> dict | None:
        """A web job as last recorded, or None."""
        with self._connect() as db:
            return liveness.load_job(db, job_id)

    # --- runs ---------------------------------------------------------------------------

    def save_run(self, record: RunRecord) -> None:
        """Insert or update the run row (attempts are saved with :meth:`save_attempt`)."""
        parser = record.providers.get("parser", {})
        validator = record.providers.get("validator", {})
        usage = record.usage()
        row = {
            "id": record.id, "created_at": record.created_at, "finished_at": record.finished_at,
            "protocol_name": record.protocol_name, "protocol_sha256": record.protocol_sha256,
            "protocol_text": record.protocol_text,
            "layout_json": record.layout.model_dump_json(), "platform": record.platform,
            "parser": record.parser, "validator": record.validator, "mapping": record.mapping,
            "parser_provider": parser.get("provider"), "parser_model": parser.get("model"),
            "parser_snapshot": parser.get("snapshot"), "parser_endpoint": parser.get("endpoint"),
            "parser_sdk_version": parser.get("sdk_version"),
            "validator_model": validator.get("model"),
            "validator_snapshot": validator.get("snapshot"),
            "call_params_json": json.dumps(record.call_params),
            "attempts_max": record.attempts_max, "attempts_used": len(record.attempts),
            "outcome": record.outcome, "passed": int(record.passed), "error": record.error,
            "verification": record.verification.value if record.verification else None,
            "input_tokens": usage.input_tokens, "output_tokens": usage.output_tokens,
            "cost_usd": record.cost_usd(),
            "record_json": record.model_dump_json(exclude={"attempts"}),
        }
        columns = ", ".join(row)
        marks = ", ".join(f":{k}" for k in row)
        updates = ", ".join(f"{k}=excluded.{k}" for k in row if k != "id")
        with self._write() as db:
            db.execute(f"INSERT INTO runs ({columns}) VALUES ({marks}) "
                       f"ON CONFLICT(id) DO UPDATE SET {updates}", row)
            liveness.track_owner(db, record.id, finished=record.finished_at is not None)

    def save_attempt(self, run_id: str, attempt: AttemptRecord) -> None:
        usage_in = sum(u.input_tokens for u in (attempt.parser_usage, attempt.validator_usage)
                       if u is not None)
        usage_out = sum(u.output_tokens for u in (attempt.parser_usage, attempt.validator_usage)
                        if u is not None)
        with self._write() as db:
            db.execute(
                "INSERT OR REPLACE INTO attempts (run_id, number, started_at, passed, "
                "failed_stage, error, findings_json, parse_s, compile_s, simulate_s, "
                "validate_s, input_tokens, output_tokens, cost_usd, record_json) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (run_id, attempt.number, attempt.started_at, int(attempt.passed),
                 attempt.failed_stage, attempt.error,
                 json.dumps([f.model_dump(mode="json") for f in attempt.findings]),
                 attempt.latency.parse_s, attempt.latency.compile_s,
                 attempt.latency.simulate_s, attempt.latency.validate_s,
                 usage_in, usage_out, attempt.cost_usd, attempt.model_dump_json()),
            )

    def _resolve_id(self, db: sqlite3.Connection, run_id: str) -> str:
        rows = db.execute("SELECT id FROM runs WHERE id = ? OR id LIKE ? ESCAPE '\\' "
                          "ORDER BY id LIMIT 3", (run_id, like_prefix(run_id))).fetchall()
        exact = [r[0] for r in rows if r[0] == run_id]
        if exact:
            return exact[0]
        if not rows:
            raise InputError(f"no run {run_id!r} in {self.path} (see 'plateflow runs list')")
        if len(rows) > 1:
            raise InputError(f"run id {run_id!r} is ambiguous: give more characters")
        return rows[0][0]

    def resolve_id(self, run_id: str) -> str:
        """The full id of a run given its id or a unique prefix."""
        with self._connect() as db:
            return self._resolve_id(db, run_id)

    def get_run(self, run_id: str) -> RunRecord:
        """The full record (with attempts); ``run_id`` may be a unique prefix."""
        with self._connect() as db:
            full = self._resolve_id(db, run_id)
            (data,) = db.execute("SELECT record_json FROM runs WHERE id = ?", (full,)).fetchone()
            attempts = [row[0] for row in db.execute(
                "SELECT record_json FROM attempts WHERE run_id = ? ORDER BY number", (full,))]
        record = RunRecord.model_validate_json(data)
        record.attempts = [AttemptRecord.model_validate_json(a) for a in attempts]
        return record

    def list_runs(self, *, limit: int = 20, outcome: str | None = None,
                  passed: bool | None = None, protocol_sha256: str | None = None,
                  parser: str | None = None) -> list[RunSummary]:
        """Newest first, filtered."""
        where, args = [], []
        if outcome:
            where.append("outcome = ?")
            args.append(outcome)
        if passed is not None:
            where.append("passed = ?")
            args.append(int(passed))
        if protocol_sha256:
            where.append("protocol_sha256 LIKE ? ESCAPE '\\'")
            args.append(like_prefix(protocol_sha256))
        if parser:
            where.append("parser = ?")
            args.append(parser)
        clause = f"WHERE {' AND '.join(where)}" if where else ""
        query = (
            "SELECT id, created_at, protocol_name, protocol_sha256, parser, validator, mapping, "
            "outcome, passed, attempts_used, error, "
            "EXISTS (SELECT 1 FROM approvals a WHERE a.run_id = runs.id "
            "AND a.decision = 'approved'), verification "
            f"FROM runs {clause} ORDER BY created_at DESC, id DESC LIMIT ?"
        )
        with self._connect() as db:
            rows = db.execute(query, (*args, max(1, limit))).fetchall()
        keys = ("id", "created_at", "protocol_name", "protocol_sha256", "parser", "validator",
                "mapping", "outcome", "passed", "attempts_used", "error", "approved",
                "verification")
        return [RunSummary(**dict(zip(keys, row, strict=True))) for row in rows]

    def delete_run(self, run_id: str) -> None:
        with self._write() as db:
            db.execute("DELETE FROM runs WHERE id = ?", (self._resolve_id(db, run_id),))

    # --- artifacts ----------------------------------------------------------------------

    def attach(self, run_id: str, name: str, data: Any, *, attempt: int | None = None,
               kind: str = "json", created_by: str = "") -> int:
        """Attach JSON-serializable ``data`` to a run; returns the artifact id."""
        try:
            payload = json.dumps(data, ensure_ascii=False)
        except (TypeError, ValueError) as exc:
            raise InputError(f"artifact {name!r} is not JSON-serializable: {exc}") from None
        with self._write() as db:
            full = self._resolve_id(db, run_id)
            cursor = db.execute(
                "INSERT INTO artifacts (run_id, attempt, name, kind, created_by, created_at, "
                "data_json) VALUES (?, ?, ?, ?, ?, ?, ?)",
                (full, attempt, name, kind, created_by, now_iso(), payload))
            return int(cursor.lastrowid or 0)

    def artifacts(self, run_id: str, name: str | None = None) -> list[Artifact]:
        with self._connect() as db:
            full = self._resolve_id(db, run_id)
            query = ("SELECT id, run_id, attempt, name, kind, created_by, created_at, data_json "
                     "FROM artifacts WHERE run_id = ?")
            args: list[Any] = [full]
            if name is not None:
                query += " AND name = ?"
                args.append(name)
            rows = db.execute(query + " ORDER BY id", args).fetchall()
        return [Artifact(id=r[0], run_id=r[1], attempt=r[2], name=r[3], kind=r[4],
                         created_by=r[5], created_at=r[6], data=json.loads(r[7])) for r in rows]

    # --- approvals ----------------------------------------------------------------------

    def approve(self, run_id: str, approver: str, *, note: str = "",
                decision: Literal["approved", "rejected"] = "approved",
                acknowledge_warnings: bool = False) -> Approval:
        """Record who approved (or rejected) a run; only a verified run can be approved,
        and a NEEDS REVIEW run only with ``acknowledge_warnings`` (its warnings read)."""
        if not approver.strip():
            raise InputError("an approval needs the approver's name")
        with self._write() as db:
            full = self._resolve_id(db, run_id)
            passed, verification = db.execute(
                "SELECT passed, verification FROM runs WHERE id = ?", (full,)).fetchone()
            if decision == "approved" and not passed:
                raise InputError(f"run {full} did not pass validation: only a verified run can "
                                 "be approved for execution")
            if decision == "approved" and verification == "needs_review" \
                    and not acknowledge_warnings:
                raise InputError(f"run {full} NEEDS REVIEW: read its warnings and approve with "
                                 "the acknowledgement of each of them")
            stamp = now_iso()
            cursor = db.execute(
                "INSERT INTO approvals (run_id, approver, decision, note, approved_at) "
                "VALUES (?, ?, ?, ?, ?)", (full, approver.strip(), decision, note, stamp))
            return Approval(id=int(cursor.lastrowid or 0), run_id=full,
                            approver=approver.strip(), decision=decision, note=note,
                            approved_at=stamp)

    def approvals(self, run_id: str) -> list[Approval]:
        with self._connect() as db:
            full = self._resolve_id(db, run_id)
            rows = db.execute("SELECT id, run_id, approver, decision, note, approved_at FROM "
                              "approvals WHERE run_id = ? ORDER BY id", (full,)).fetchall()
        return [Approval(id=r[0], run_id=r[1], approver=r[2], decision=r[3], note=r[4],
                         approved_at=r[5]) for r in rows]
