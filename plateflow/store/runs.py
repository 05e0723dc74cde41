"""The run store: every translation run, its attempts, artifacts, approvals and web jobs.

One API over two databases, chosen by a URL (see :mod:`plateflow.store.backend`):
a path or ``sqlite:///PATH`` is a SQLite file, ``postgresql://USER@HOST/DB`` a
PostgreSQL database.  Where, in order: the ``location`` argument (``--store URL``),
``$PLATEFLOW_STORE``, ``[store] url`` in the config file, ``$PLATEFLOW_HOME/runs.sqlite``,
``~/.plateflow/runs.sqlite``.

Safe for concurrent writers (the web app's server and worker processes and an
evaluation sweep write at once): every operation opens its own short-lived
connection and each write is one transaction.  SQLite runs in WAL mode with a busy
timeout and takes the write lock at the start (writers queue instead of failing);
PostgreSQL needs no more than its row locks.  The schema is brought up to date on
open by numbered migrations (:mod:`plateflow.store.migrations`).
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Literal

from plateflow.errors import InputError
from plateflow.gcpause import gc_paused
from plateflow.loop.record import AttemptRecord, RunRecord, now_iso
from plateflow.model.shared_json import sequence_json, with_field_json
from plateflow.store import liveness, migrations, queue
from plateflow.store.backend import (
    Connection,
    StoreError,
    StoreTarget,
    connect,
    db_errors,
    parse_store_url,
    transaction,
)
from plateflow.store.compress import CorruptRecordError, is_packed, pack, unpack
from plateflow.store.location import (
    default_store_path,
    default_store_url,
    like_prefix,
)
from plateflow.store.models import Approval, Artifact, RunSummary

__all__ = ["Approval", "Artifact", "RunStore", "RunSummary", "StoreError",
           "default_store_path", "default_store_url"]


class RunStore:
    """Open (and create or migrate if needed) the store at ``location``.

    ``location`` is a path, ``sqlite:///PATH`` or ``postgresql://...`` (default:
    :func:`default_store_url`).  ``path`` is the SQLite file (None on PostgreSQL),
    ``location`` the display form (a PostgreSQL URL without its password).

    Other modules that keep their own tables in the store use the connection
    contract: ``with store.connect() as db`` (autocommit reads) and ``with
    store.write() as db`` (one transaction, committed on exit, rolled back on an
    exception) yield a :class:`~plateflow.store.backend.Connection` whose
    ``db.execute(sql, params)`` takes ``?`` placeholders on both databases and
    returns a cursor (``fetchone``/``fetchall``/iteration/``rowcount``);
    ``db.insert_id(sql, params)`` runs an INSERT and returns the new ``id``;
    ``db.script(ddl)`` runs DDL written for SQLite on either.  Write portable SQL
    (``ON CONFLICT``, not ``INSERT OR REPLACE``; no ``PRAGMA``).  Their tables are
    created by a numbered migration in :mod:`plateflow.store.migrations`.
    """

    def __init__(self, location: str | os.PathLike[str] | None = None) -> None:
        self.target: StoreTarget = parse_store_url(
            location if location is not None else default_store_url())
        self.path: Path | None = self.target.path
        self.location = self.target.display
        self.dialect = self.target.dialect
        # Packed records as bytes where the database keeps bytes in a TEXT column as they
        # are (SQLite), as base64 text on PostgreSQL: see plateflow.store.compress.
        self._binary = self.dialect == "sqlite"
        try:
            if self.path is not None:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                with connect(self.target) as db:
                    db.execute("PRAGMA journal_mode=WAL")
            migrations.migrate(self.target)
            self.recover()  # runs and jobs a killed process left "running"
        except StoreError:
            raise
        except (OSError, *db_errors()) as exc:
            hint = ("pass --store PATH or set $PLATEFLOW_HOME to a writable folder"
                    if self.path is not None else
                    "check the server is running, the URL, and that the user may create "
                    "tables in that database")
            raise StoreError(f"cannot open the run store {self.location}: "
                             f"{_first_line(exc)} ({hint})") from None

    def __repr__(self) -> str:
        return f"RunStore({self.location!r})"

    @contextmanager
    def connect(self) -> Iterator[Connection]:
        """A connection for reads (autocommit); see the class docstring."""
        try:
            with connect(self.target) as db:
                yield db
        except db_errors() as exc:
            raise StoreError(f"cannot read the run store {self.location}: "
                             f"{_first_line(exc)}") from None

    @contextmanager
    def write(self) -> Iterator[Connection]:
        """A connection inside one transaction; see the class docstring."""
        try:
            with transaction(self.target) as db:
                yield db
        except db_errors() as exc:
            raise StoreError(f"cannot write the run store {self.location}: "
                             f"{_first_line(exc)}") from None

    _connect = connect  # the names modules and tests used before the contract
    _write = write

    def recover(self) -> list[str]:
        """Mark runs and web jobs whose process is gone as interrupted; the run ids.

        Runs on every open; the web app also calls it when a worker process ended.
        """
        with self._write() as db:
            queue.release_dead(db)  # queued jobs another process may start: not lost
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

    def release_job(self, job_id: str) -> bool:
        """Give a queued job (with its request kept) to any server process sharing the
        store; False if it started or finished (see :mod:`plateflow.store.queue`)."""
        with self._write() as db:
            return queue.release(db, job_id)

    def claim_job(self) -> dict | None:
        """Take the oldest released job for this process (id, kind, client, created_at,
        payload), or None; two processes never get the same job."""
        with self._write() as db:
            return queue.claim(db)

    def request_cancel(self, job_id: str) -> bool:
        """Ask whichever server process runs the job to cancel it; False if finished."""
        with self._write() as db:
            return liveness.request_cancel(db, job_id)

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
            # The layout once (packed), not also inside record_json: see get_run.
            "layout_json": pack(record.layout.model_dump_json(), binary=self._binary),
            "platform": record.platform,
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
            "record_json": pack(record.model_dump_json(exclude={"attempts", "layout"}),
                                binary=self._binary),
        }
        columns = ", ".join(row)
        marks = ", ".join("?" for _ in row)
        updates = ", ".join(f"{k}=excluded.{k}" for k in row if k != "id")
        with self._write() as db:
            db.execute(f"INSERT INTO runs ({columns}) VALUES ({marks}) "
                       f"ON CONFLICT(id) DO UPDATE SET {updates}", tuple(row.values()))
            liveness.track_owner(db, record.id, finished=record.finished_at is not None)

    def save_attempt(self, run_id: str, attempt: AttemptRecord) -> None:
        usage_in = sum(u.input_tokens for u in (attempt.parser_usage, attempt.validator_usage)
                       if u is not None)
        usage_out = sum(u.output_tokens for u in (attempt.parser_usage, attempt.validator_usage)
                        if u is not None)
        with self._write() as db:
            db.execute(
                "INSERT INTO attempts (run_id, number, started_at, passed, "
                "failed_stage, error, findings_json, parse_s, compile_s, simulate_s, "
                "validate_s, input_tokens, output_tokens, cost_usd, record_json) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) "
                "ON CONFLICT (run_id, number) DO UPDATE SET " + ", ".join(
                    f"{c}=excluded.{c}" for c in _ATTEMPT_UPDATE),
                (run_id, attempt.number, attempt.started_at, int(attempt.passed),
                 attempt.failed_stage, attempt.error,
                 json.dumps([f.model_dump(mode="json") for f in attempt.findings]),
                 attempt.latency.parse_s, attempt.latency.compile_s,
                 attempt.latency.simulate_s, attempt.latency.validate_s,
                 usage_in, usage_out, attempt.cost_usd,
                 # compressed: it grows with the plan; its JSON bytes as pydantic writes
                 # them (model_dump_json's str would be decoded and encoded again: 8 MB
                 # each way at 1536 wells), each repeated command object written once
                 pack(_attempt_json(attempt), binary=self._binary)),
            )

    def _resolve_id(self, db: Connection, run_id: str) -> str:
        rows = db.execute("SELECT id FROM runs WHERE id = ? OR id LIKE ? ESCAPE '\\' "
                          "ORDER BY id LIMIT 3", (run_id, like_prefix(run_id))).fetchall()
        exact = [r[0] for r in rows if r[0] == run_id]
        if exact:
            return exact[0]
        if not rows:
            raise InputError(f"no run {run_id!r} in {self.location} (see 'plateflow runs list')")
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
            data, layout = db.execute("SELECT record_json, layout_json FROM runs WHERE id = ?",
                                      (full,)).fetchone()
            attempts = [row[0] for row in db.execute(
                "SELECT record_json FROM attempts WHERE run_id = ? ORDER BY number", (full,))]
        with gc_paused():  # a 1536-well attempt is ~0.1 M objects, none in a cycle
            record = RunRecord.model_validate_json(run_record_json(data, layout))
            record.attempts = [AttemptRecord.model_validate_json(unpack(a)) for a in attempts]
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
            return db.insert_id(
                "INSERT INTO artifacts (run_id, attempt, name, kind, created_by, created_at, "
                "data_json) VALUES (?, ?, ?, ?, ?, ?, ?)",
                (full, attempt, name, kind, created_by, now_iso(), payload))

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
            new_id = db.insert_id(
                "INSERT INTO approvals (run_id, approver, decision, note, approved_at) "
                "VALUES (?, ?, ?, ?, ?)", (full, approver.strip(), decision, note, stamp))
            return Approval(id=new_id, run_id=full,
                            approver=approver.strip(), decision=decision, note=note,
                            approved_at=stamp)

    def approvals(self, run_id: str) -> list[Approval]:
        with self._connect() as db:
            full = self._resolve_id(db, run_id)
            rows = db.execute("SELECT id, run_id, approver, decision, note, approved_at FROM "
                              "approvals WHERE run_id = ? ORDER BY id", (full,)).fetchall()
        return [Approval(id=r[0], run_id=r[1], approver=r[2], decision=r[3], note=r[4],
                         approved_at=r[5]) for r in rows]


def run_record_json(record_json: str | bytes, layout_json: str | bytes) -> str:
    """The JSON of a stored run record (without attempts) from its two columns.

    A packed ``record_json`` (written since issue 15) leaves the layout out, which
    ``layout_json`` holds; it goes back in as the object's first key (pydantic reads keys in
    any order).  An older row's plain ``record_json`` still holds its layout itself.
    """
    if not is_packed(record_json):
        return unpack(record_json)
    text = unpack(record_json)
    if not text.startswith("{"):
        raise CorruptRecordError("a stored run record is not a JSON object: the run store "
                                 "file was changed outside plateflow; remove that run")
    rest = text[1:].lstrip()
    return '{"layout":' + unpack(layout_json) + ("," if rest != "}" else "") + rest


_ATTEMPT_UPDATE = ("started_at", "passed", "failed_stage", "error", "findings_json", "parse_s",
                   "compile_s", "simulate_s", "validate_s", "input_tokens", "output_tokens",
                   "cost_usd", "record_json")


def _first_line(exc: BaseException) -> str:
    """A database error's message, first line only (psycopg adds context lines)."""
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def _attempt_json(attempt: AttemptRecord) -> bytes:
    """``AttemptRecord``'s ``to_json`` of ``attempt``: the same bytes, with its sequence's
    repeated command objects written once (:mod:`plateflow.model.shared_json`)."""
    if attempt.sequence is None or type(attempt) is not AttemptRecord:
        return AttemptRecord.__pydantic_serializer__.to_json(attempt)
    return with_field_json(attempt, "sequence", sequence_json(attempt.sequence))
