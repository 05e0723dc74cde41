"""Accounts of a shared plateflow: users, sessions, API tokens, settings (portable SQL).

The tables live in the run store beside the runs.  The SQL is the subset that SQLite
and PostgreSQL share: TEXT/INTEGER columns, ``?`` placeholders, ISO time strings and
ids made here (no AUTOINCREMENT).  The audit trail and the signed approvals are in
:mod:`plateflow.store.audit`; :func:`create_tables` makes all of them.

Secrets are never stored: a password is kept as its argon2id hash (argon2-cffi, the
``lab`` extra), a session id and an API token as their sha256 (both are 256-bit random
values, so a fast hash is enough; what matters is that a stolen database holds no
usable credential).  A token is shown once, when it is made.

Every function takes the run store (anything with ``_connect()``/``_write()`` context
managers, or ``connect()``/``write()``, yielding a connection with ``execute``).
"""

from __future__ import annotations

import hashlib
import secrets
from datetime import UTC, datetime, timedelta
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from plateflow.errors import InputError
from plateflow.regex_cache import compile as re_compile  # kept on disk

Role = Literal["author", "reviewer", "admin"]
ROLES: tuple[str, ...] = ("author", "reviewer", "admin")
"""Each role may do what the ones before it may: a reviewer also translates, an admin
also approves."""

SESSION_HOURS = 12
TOKEN_PREFIX = "pf_"
NAME_RE = re_compile(r"^[A-Za-z0-9][A-Za-z0-9._@-]{0,63}$")
MIN_PASSWORD = 10

DDL = (
    """CREATE TABLE IF NOT EXISTS users (
        name          TEXT PRIMARY KEY,
        role          TEXT NOT NULL,
        password_hash TEXT NOT NULL,
        created_at    TEXT NOT NULL,
        created_by    TEXT NOT NULL DEFAULT '',
        disabled      INTEGER NOT NULL DEFAULT 0
    )""",
    """CREATE TABLE IF NOT EXISTS sessions (
        id_sha256  TEXT PRIMARY KEY,
        user_name  TEXT NOT NULL,
        csrf       TEXT NOT NULL,
        created_at TEXT NOT NULL,
        expires_at TEXT NOT NULL
    )""",
    """CREATE TABLE IF NOT EXISTS api_tokens (
        id           TEXT PRIMARY KEY,
        token_sha256 TEXT NOT NULL UNIQUE,
        user_name    TEXT NOT NULL,
        label        TEXT NOT NULL DEFAULT '',
        created_at   TEXT NOT NULL,
        last_used_at TEXT,
        revoked      INTEGER NOT NULL DEFAULT 0
    )""",
    """CREATE TABLE IF NOT EXISTS settings (
        key   TEXT PRIMARY KEY,
        value TEXT NOT NULL
    )""",
)


AUDIT_DDL = (
    """CREATE TABLE IF NOT EXISTS audit_events (
        seq         INTEGER NOT NULL UNIQUE,
        id          TEXT PRIMARY KEY,
        at          TEXT NOT NULL,
        actor       TEXT NOT NULL,
        kind        TEXT NOT NULL,
        object      TEXT NOT NULL DEFAULT '',
        detail      TEXT NOT NULL DEFAULT '',
        client      TEXT NOT NULL DEFAULT '',
        prev_sha256 TEXT NOT NULL,
        sha256      TEXT NOT NULL
    )""",
    "CREATE INDEX IF NOT EXISTS audit_object ON audit_events (object)",
    """CREATE TABLE IF NOT EXISTS signoffs (
        id                TEXT PRIMARY KEY,
        run_id            TEXT NOT NULL,
        decision          TEXT NOT NULL,
        account           TEXT NOT NULL,
        role              TEXT NOT NULL DEFAULT '',
        authenticated     INTEGER NOT NULL DEFAULT 0,
        at                TEXT NOT NULL,
        digest            TEXT NOT NULL DEFAULT '',
        outcome           TEXT NOT NULL DEFAULT '',
        acknowledged_json TEXT NOT NULL DEFAULT '[]',
        reason            TEXT NOT NULL DEFAULT '',
        revokes           TEXT NOT NULL DEFAULT ''
    )""",
    "CREATE INDEX IF NOT EXISTS signoffs_run ON signoffs (run_id)",
)



def create_tables(db: Any) -> None:
    """Create the account, audit and sign-off tables on an open connection (idempotent;
    :class:`plateflow.store.RunStore` calls it on open)."""
    for statement in (*DDL, *AUDIT_DDL):
        db.execute(statement)


def reader(store: Any) -> Any:
    """The store's read connection context manager (``connect`` once the store has it)."""
    return store.connect() if hasattr(store, "connect") else store._connect()


def writer(store: Any) -> Any:
    """The store's write transaction context manager."""
    return store.write() if hasattr(store, "write") else store._write()


def now() -> datetime:
    return datetime.now(UTC)


def iso(stamp: datetime) -> str:
    return stamp.isoformat(timespec="seconds")


def sha256(value: str) -> str:
    return hashlib.sha256(value.encode("utf-8")).hexdigest()


class User(BaseModel):
    """An account (never with its password hash)."""

    # defer_build: an offline translate never validates this model; it is built on first
    # use, not at import (issue 15)
    model_config = ConfigDict(extra="forbid", defer_build=True)

    name: str
    role: Role
    created_at: str
    created_by: str = ""
    disabled: bool = False

    def may(self, role: str) -> bool:
        """Whether this account holds ``role`` or a higher one."""
        return not self.disabled and ROLES.index(self.role) >= ROLES.index(role)


HASHER_OPTIONS: dict[str, int] = {}
"""argon2 cost parameters (empty: argon2-cffi's defaults, RFC 9106's low-memory profile);
the tests lower them, a verify takes the cost stored in the hash itself."""


def _hasher() -> Any:
    try:
        from argon2 import PasswordHasher
    except ImportError:
        raise InputError("accounts need argon2-cffi: pip install 'plateflow[lab]'") from None
    return PasswordHasher(**HASHER_OPTIONS)


def check_name(name: str) -> str:
    if not NAME_RE.match(name):
        raise InputError(f"account name {name!r}: use 1-64 letters, digits, '.', '_', '@' or "
                         "'-', starting with a letter or digit")
    return name


def check_role(role: str) -> Role:
    if role not in ROLES:
        raise InputError(f"role {role!r}: use one of {', '.join(ROLES)}")
    return role  # type: ignore[return-value]


def add_user(store: Any, name: str, role: str, password: str, *, by: str = "") -> User:
    """Create an account; refused when the name exists or the password is short."""
    check_name(name)
    check_role(role)
    if len(password) < MIN_PASSWORD:
        raise InputError(f"the password of {name} is {len(password)} characters: use at "
                         f"least {MIN_PASSWORD}")
    hashed = _hasher().hash(password)
    stamp = iso(now())
    with writer(store) as db:
        if db.execute("SELECT 1 FROM users WHERE name = ?", (name,)).fetchone():
            raise InputError(f"account {name} exists already (see 'plateflow users list')")
        db.execute("INSERT INTO users (name, role, password_hash, created_at, created_by, "
                   "disabled) VALUES (?, ?, ?, ?, ?, 0)", (name, role, hashed, stamp, by))
    return User(name=name, role=role, created_at=stamp, created_by=by)  # type: ignore[arg-type]


def _user(row: Any) -> User:
    return User(name=row[0], role=row[1], created_at=row[2], created_by=row[3],
                disabled=bool(row[4]))


def get_user(store: Any, name: str) -> User | None:
    with reader(store) as db:
        row = db.execute("SELECT name, role, created_at, created_by, disabled FROM users "
                         "WHERE name = ?", (name,)).fetchone()
    return _user(row) if row else None


def list_users(store: Any) -> list[User]:
    with reader(store) as db:
        rows = db.execute("SELECT name, role, created_at, created_by, disabled FROM users "
                          "ORDER BY name").fetchall()
    return [_user(r) for r in rows]


def has_admin(store: Any) -> bool:
    """Whether an enabled admin account exists (a shared server needs one to start)."""
    with reader(store) as db:
        return db.execute("SELECT 1 FROM users WHERE role = 'admin' AND disabled = 0"
                          ).fetchone() is not None


def check_password(store: Any, name: str, password: str) -> User | None:
    """The account when ``password`` is its password, else None (also for no such name)."""
    with reader(store) as db:
        row = db.execute("SELECT password_hash FROM users WHERE name = ? AND disabled = 0",
                         (name,)).fetchone()
    hasher = _hasher()
    if row is None:
        # Hash anyway so that a wrong name takes as long as a wrong password.
        hasher.hash(password)
        return None
    from argon2.exceptions import VerificationError

    try:
        hasher.verify(row[0], password)
    except (VerificationError, ValueError):
        return None
    return get_user(store, name)


def set_disabled(store: Any, name: str, disabled: bool) -> None:
    """Disable (or enable again) an account; disabling also ends its sessions at once.

    Its API tokens stop working while it is disabled (they name a disabled account)."""
    with writer(store) as db:
        row = db.execute("SELECT role FROM users WHERE name = ?", (name,)).fetchone()
        if row is None:
            raise InputError(f"no account {name} (see 'plateflow users list')")
        other_admins = db.execute("SELECT COUNT(*) FROM users WHERE role = 'admin' AND "
                                  "disabled = 0 AND name <> ?", (name,)).fetchone()[0]
        if disabled and row[0] == "admin" and not other_admins:
            raise InputError(f"{name} is the last enabled admin: add another admin first")
        db.execute("UPDATE users SET disabled = ? WHERE name = ?", (int(disabled), name))
        if disabled:
            db.execute("DELETE FROM sessions WHERE user_name = ?", (name,))


def revoke_tokens(store: Any, name: str) -> int:
    """Revoke every live API token of ``name``; how many were revoked."""
    with writer(store) as db:
        count = int(db.execute("SELECT COUNT(*) FROM api_tokens WHERE user_name = ? AND "
                               "revoked = 0", (name,)).fetchone()[0])
        db.execute("UPDATE api_tokens SET revoked = 1 WHERE user_name = ?", (name,))
    return count


# --- sessions ---------------------------------------------------------------------------


def start_session(store: Any, name: str, hours: int = SESSION_HOURS) -> tuple[str, str]:
    """A new session for ``name``: (the cookie value, the session's CSRF token)."""
    session_id, csrf = secrets.token_urlsafe(32), secrets.token_urlsafe(32)
    start = now()
    with writer(store) as db:
        db.execute("DELETE FROM sessions WHERE expires_at < ?", (iso(start),))
        db.execute("INSERT INTO sessions (id_sha256, user_name, csrf, created_at, expires_at) "
                   "VALUES (?, ?, ?, ?, ?)", (sha256(session_id), name, csrf, iso(start),
                                              iso(start + timedelta(hours=hours))))
    return session_id, csrf


def session_user(store: Any, session_id: str) -> tuple[User, str] | None:
    """The account and CSRF token of a live session, or None (unknown or expired)."""
    with reader(store) as db:  # one query: this runs on every request of a session
        row = db.execute("SELECT s.csrf, s.expires_at, u.name, u.role, u.created_at, "
                         "u.created_by, u.disabled FROM sessions s JOIN users u ON "
                         "u.name = s.user_name WHERE s.id_sha256 = ?",
                         (sha256(session_id),)).fetchone()
    if row is None or row[1] < iso(now()):
        return None
    user = _user(row[2:])
    return None if user.disabled else (user, row[0])


def end_session(store: Any, session_id: str) -> None:
    with writer(store) as db:
        db.execute("DELETE FROM sessions WHERE id_sha256 = ?", (sha256(session_id),))


# --- API tokens -------------------------------------------------------------------------


def add_token(store: Any, name: str, label: str = "") -> str:
    """Make an API token for account ``name``; the token itself is returned only here."""
    if get_user(store, name) is None:
        raise InputError(f"no account {name} (see 'plateflow users list')")
    token = TOKEN_PREFIX + secrets.token_urlsafe(32)
    with writer(store) as db:
        db.execute("INSERT INTO api_tokens (id, token_sha256, user_name, label, created_at, "
                   "revoked) VALUES (?, ?, ?, ?, ?, 0)",
                   (secrets.token_hex(8), sha256(token), name, label[:200], iso(now())))
    return token


def token_user(store: Any, token: str) -> User | None:
    """The account an API token belongs to, or None (unknown, revoked, disabled account)."""
    with reader(store) as db:
        row = db.execute("SELECT u.name, u.role, u.created_at, u.created_by, u.disabled FROM "
                         "api_tokens t JOIN users u ON u.name = t.user_name WHERE "
                         "t.token_sha256 = ? AND t.revoked = 0", (sha256(token),)).fetchone()
    user = _user(row) if row else None
    return None if user is None or user.disabled else user


def token_count(store: Any, name: str) -> int:
    with reader(store) as db:
        return int(db.execute("SELECT COUNT(*) FROM api_tokens WHERE user_name = ? AND "
                              "revoked = 0", (name,)).fetchone()[0])


# --- settings ---------------------------------------------------------------------------


def self_approval_allowed(store: Any) -> bool:
    """Whether the author of a run may approve it (off unless an admin allowed it)."""
    with reader(store) as db:
        row = db.execute("SELECT value FROM settings WHERE key = 'self_approval'").fetchone()
    return bool(row) and row[0] == "1"


def set_self_approval(store: Any, allowed: bool) -> None:
    with writer(store) as db:
        db.execute("DELETE FROM settings WHERE key = 'self_approval'")
        db.execute("INSERT INTO settings (key, value) VALUES ('self_approval', ?)",
                   ("1" if allowed else "0",))
