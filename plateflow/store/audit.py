"""The audit trail and the signed approvals (sign-offs) of the run store (portable SQL).

``audit_events`` is append-only: this module has no function that changes or deletes a
row.  Each event carries the sha256 of the one before it (a hash chain), so an edit
made behind plateflow's back (in the database directly) shows in :func:`verify_chain`.
``seq`` is unique: two writers that raced for the same place fail instead of forking
the chain.

``signoffs`` records each approval, rejection and revocation of a run: the account,
its role, the time, the plan digest, the outcome the signer saw and each NEEDS REVIEW
warning acknowledged.  A sign-off is never edited; an approval is withdrawn by a later
``revoked`` record that names it, with a reason.
"""

from __future__ import annotations

import csv
import io
import json
import secrets
from datetime import UTC, datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from plateflow.errors import InputError, PlateflowError
from plateflow.store.accounts import reader, sha256, writer

KINDS: tuple[str, ...] = (
    "login", "login_failed", "logout", "translate", "edit", "approve", "reject", "revoke",
    "export", "download", "user_add", "token_add", "settings", "user_disable", "user_enable",
    "token_revoke",
)
"""Every kind of audit event (one per thing a quality system asks about)."""

GENESIS = "0" * 64
_PG_AUDIT_LOCK = 5_148_260_418  # the advisory lock audit writers share on PostgreSQL

COLUMNS = ("seq", "id", "at", "actor", "kind", "object", "detail", "client")


def _stamp() -> str:
    # Microseconds: events of one request keep their order when read back by time.
    return datetime.now(UTC).isoformat(timespec="microseconds")


class AuditEvent(BaseModel):
    """One line of the audit trail."""

    model_config = ConfigDict(extra="forbid")

    seq: int
    id: str
    at: str
    actor: str
    kind: str
    object: str = ""
    detail: str = ""
    client: str = ""


def _chain_hash(prev: str, fields: tuple) -> str:
    return sha256(prev + json.dumps([str(f) for f in fields], ensure_ascii=False))


def record(store: Any, kind: str, actor: str, obj: str = "", detail: str = "",
           client: str = "") -> AuditEvent:
    """Append one event; ``kind`` must be one of :data:`KINDS`."""
    if kind not in KINDS:
        raise InputError(f"audit event kind {kind!r} is not one of {', '.join(KINDS)}")
    for attempt in range(RACE_RETRIES):
        event_id, at = secrets.token_hex(8), _stamp()
        try:
            with writer(store) as db:
                if getattr(db, "dialect", "sqlite") == "postgresql":
                    # Server processes append at once: queue them on one lock for the
                    # chain's tail (SQLite's write transaction already does).
                    db.execute("SELECT pg_advisory_xact_lock(?)", (_PG_AUDIT_LOCK,))
                last = db.execute("SELECT seq, sha256 FROM audit_events ORDER BY seq DESC "
                                  "LIMIT 1").fetchone()
                seq, prev = (int(last[0]) + 1, last[1]) if last else (1, GENESIS)
                fields = (seq, event_id, at, actor, kind, obj, detail[:2000], client)
                db.execute("INSERT INTO audit_events (seq, id, at, actor, kind, object, detail, "
                           "client, prev_sha256, sha256) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                           (*fields, prev, _chain_hash(prev, fields)))
        except PlateflowError as exc:
            # The UNIQUE seq is the backstop: a writer that lost a race for its place (a
            # database without the lock above) tries again on the new end of the chain.
            if isinstance(exc, InputError) or attempt == RACE_RETRIES - 1:
                raise
            continue
        return AuditEvent(**dict(zip(COLUMNS, fields, strict=True)))
    raise AssertionError("unreachable")


RACE_RETRIES = 5


def failed_logins(store: Any, name: str, since: str) -> int:
    """How many failed sign-ins named ``name`` since the ISO time ``since``."""
    with reader(store) as db:
        return int(db.execute("SELECT COUNT(*) FROM audit_events WHERE object = ? AND "
                              "kind = 'login_failed' AND at > ?", (name, since)).fetchone()[0])


def events(store: Any, *, obj: str | None = None, kind: str | None = None,
           actor: str | None = None, limit: int = 1000) -> list[AuditEvent]:
    """Events oldest first, filtered by object (a run id), kind or actor; the newest
    ``limit`` of them."""
    where, args = [], []
    for column, value in (("object", obj), ("kind", kind), ("actor", actor)):
        if value:
            where.append(f"{column} = ?")
            args.append(value)
    clause = f"WHERE {' AND '.join(where)}" if where else ""
    with reader(store) as db:
        rows = db.execute(f"SELECT {', '.join(COLUMNS)} FROM audit_events {clause} "
                          "ORDER BY seq DESC LIMIT ?", (*args, max(1, limit))).fetchall()
    return [AuditEvent(**dict(zip(COLUMNS, r, strict=True))) for r in reversed(rows)]


def verify_chain(store: Any) -> list[int]:
    """The ``seq`` of each event whose hash does not follow from its row and the one
    before (empty: the trail is as plateflow wrote it)."""
    with reader(store) as db:
        rows = db.execute(f"SELECT {', '.join(COLUMNS)}, prev_sha256, sha256 FROM "
                          "audit_events ORDER BY seq").fetchall()
    broken, prev = [], GENESIS
    for row in rows:
        fields = tuple(row[:len(COLUMNS)])
        if row[-2] != prev or row[-1] != _chain_hash(prev, fields):
            broken.append(int(row[0]))
        prev = row[-1]
    return broken


def to_csv(rows: list[AuditEvent]) -> str:
    """The events as CSV (a header line, then one line per event)."""
    out = io.StringIO()
    writer_ = csv.writer(out, lineterminator="\r\n")
    writer_.writerow(COLUMNS)
    for event in rows:
        # A cell that starts like a formula is quoted with ' so a spreadsheet shows it as text.
        writer_.writerow([_cell(getattr(event, c)) for c in COLUMNS])
    return out.getvalue()


def _cell(value: Any) -> str:
    text = str(value)
    return "'" + text if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


def run_author(store: Any, run_id: str) -> str | None:
    """The account that made run ``run_id`` (its translate or edit event), or None."""
    with reader(store) as db:
        row = db.execute("SELECT actor FROM audit_events WHERE object = ? AND kind IN "
                         "('translate', 'edit') ORDER BY seq LIMIT 1", (run_id,)).fetchone()
    return row[0] if row else None


# --- sign-offs ----------------------------------------------------------------------------

Decision = Literal["approved", "rejected", "revoked"]
SIGNOFF_COLUMNS = ("id", "run_id", "decision", "account", "role", "authenticated", "at",
                   "digest", "outcome", "acknowledged_json", "reason", "revokes")


class Signoff(BaseModel):
    """A signed approval, rejection or revocation of one run."""

    model_config = ConfigDict(extra="forbid")

    id: str
    run_id: str
    decision: Decision
    account: str
    role: str = ""
    authenticated: bool = False
    at: str
    digest: str = ""
    outcome: str = ""
    acknowledged: list[str] = []
    reason: str = ""
    revokes: str = ""


def sign(store: Any, run_id: str, decision: Decision, account: str, *, role: str = "",
         authenticated: bool = False, digest: str = "", outcome: str = "",
         acknowledged: list[str] | None = None, reason: str = "",
         revokes: str = "") -> Signoff:
    """Append a sign-off; a revocation must name a live approval of the same run."""
    if decision in ("rejected", "revoked") and not reason.strip():
        raise InputError(f"a {decision[:-1]}ion needs a reason")
    item = Signoff(id=secrets.token_hex(8), run_id=run_id, decision=decision, account=account,
                   role=role, authenticated=authenticated, at=_stamp(), digest=digest,
                   outcome=outcome, acknowledged=list(acknowledged or []),
                   reason=reason.strip(), revokes=revokes)
    with writer(store) as db:
        if decision == "revoked":
            live = live_of(_signoffs(db, run_id))
            if live is None or live.id != revokes:
                raise InputError(f"run {run_id} has no live approval {revokes or '(none named)'}"
                                 " to revoke")
        row = item.model_dump()
        row["acknowledged_json"] = json.dumps(row.pop("acknowledged"))
        row["authenticated"] = int(item.authenticated)
        db.execute(f"INSERT INTO signoffs ({', '.join(SIGNOFF_COLUMNS)}) VALUES "
                   f"({', '.join('?' for _ in SIGNOFF_COLUMNS)})",
                   tuple(row[c] for c in SIGNOFF_COLUMNS))
    return item


def _signoffs(db: Any, run_id: str) -> list[Signoff]:
    rows = db.execute(f"SELECT {', '.join(SIGNOFF_COLUMNS)} FROM signoffs WHERE run_id = ? "
                      "ORDER BY at, id", (run_id,)).fetchall()
    found = []
    for r in rows:
        data = dict(zip(SIGNOFF_COLUMNS, r, strict=True))
        data["acknowledged"] = json.loads(data.pop("acknowledged_json"))
        data["authenticated"] = bool(data["authenticated"])
        found.append(Signoff(**data))
    return found


def signoffs(store: Any, run_id: str) -> list[Signoff]:
    """A run's sign-offs, oldest first."""
    with reader(store) as db:
        return _signoffs(db, run_id)


def live_of(items: list[Signoff]) -> Signoff | None:
    """The newest approval among ``items`` that no revocation among them names."""
    revoked = {s.revokes for s in items if s.decision == "revoked"}
    live = [s for s in items if s.decision == "approved" and s.id not in revoked]
    return live[-1] if live else None


def live_approval(store: Any, run_id: str) -> Signoff | None:
    """The run's approval that no later record revoked (the newest), or None."""
    return live_of(signoffs(store, run_id))
