"""Accounts in the run store: hashed passwords, sessions, tokens, roles, settings."""

from __future__ import annotations

import pytest

pytest.importorskip("argon2")

from plateflow.errors import InputError  # noqa: E402
from plateflow.store import RunStore, accounts  # noqa: E402

FAST = {"time_cost": 1, "memory_cost": 1024, "parallelism": 1}


@pytest.fixture
def store(store_url: str, monkeypatch) -> RunStore:
    """A fresh store on each database (SQLite, then PostgreSQL where one is given)."""
    monkeypatch.setattr(accounts, "HASHER_OPTIONS", FAST)
    return RunStore(store_url)


def _column(store: RunStore, sql: str) -> list:
    with store.connect() as db:
        return [row[0] for row in db.execute(sql)]


def test_passwords_are_argon2id_hashes_never_the_text(store):
    accounts.add_user(store, "ann", "author", "ann-password-1")
    (stored,) = _column(store, "SELECT password_hash FROM users")
    assert stored.startswith("$argon2id$") and "ann-password-1" not in stored
    assert accounts.check_password(store, "ann", "ann-password-1").name == "ann"
    assert accounts.check_password(store, "ann", "ann-password-2") is None
    assert accounts.check_password(store, "nobody", "ann-password-1") is None


@pytest.mark.parametrize("name,role,password,message", [
    ("ann", "chief", "long-enough-pw", "role 'chief'"),
    ("a b", "author", "long-enough-pw", "account name"),
    ("-ann", "author", "long-enough-pw", "account name"),
    ("ann", "author", "short", "at least 10"),
])
def test_bad_accounts_are_refused_with_one_line(store, name, role, password, message):
    with pytest.raises(InputError, match=message):
        accounts.add_user(store, name, role, password)
    assert accounts.list_users(store) == []


def test_a_name_is_taken_once(store):
    accounts.add_user(store, "ann", "author", "ann-password-1")
    with pytest.raises(InputError, match="exists already"):
        accounts.add_user(store, "ann", "admin", "ann-password-2")
    assert [u.role for u in accounts.list_users(store)] == ["author"]


def test_roles_are_ordered(store):
    author = accounts.add_user(store, "ann", "author", "ann-password-1")
    reviewer = accounts.add_user(store, "rex", "reviewer", "rex-password-1")
    admin = accounts.add_user(store, "ada", "admin", "ada-password-1")
    assert author.may("author") and not author.may("reviewer")
    assert reviewer.may("author") and reviewer.may("reviewer") and not reviewer.may("admin")
    assert admin.may("reviewer") and admin.may("admin")
    assert accounts.has_admin(store)


def test_sessions_are_stored_hashed_and_expire(store):
    accounts.add_user(store, "ann", "author", "ann-password-1")
    session, csrf = accounts.start_session(store, "ann")
    assert session not in _column(store, "SELECT id_sha256 FROM sessions")
    user, token = accounts.session_user(store, session)
    assert user.name == "ann" and token == csrf and token != session
    expired, _ = accounts.start_session(store, "ann", hours=-1)
    assert accounts.session_user(store, expired) is None
    accounts.end_session(store, session)
    assert accounts.session_user(store, session) is None


def test_a_disabled_account_loses_its_session_and_tokens(store):
    accounts.add_user(store, "ann", "author", "ann-password-1")
    session, _ = accounts.start_session(store, "ann")
    token = accounts.add_token(store, "ann", "ci")
    with store.write() as db:
        db.execute("UPDATE users SET disabled = 1 WHERE name = 'ann'")
    assert accounts.session_user(store, session) is None
    assert accounts.token_user(store, token) is None
    assert accounts.check_password(store, "ann", "ann-password-1") is None


def test_tokens_are_shown_once_and_kept_as_hashes(store):
    accounts.add_user(store, "rex", "reviewer", "rex-password-1")
    one, two = accounts.add_token(store, "rex", "a"), accounts.add_token(store, "rex", "b")
    assert one != two and one.startswith(accounts.TOKEN_PREFIX)
    stored = _column(store, "SELECT token_sha256 FROM api_tokens")
    assert one not in stored and accounts.sha256(one) in stored
    assert accounts.token_user(store, one).name == "rex"
    assert accounts.token_count(store, "rex") == 2
    with pytest.raises(InputError, match="no account"):
        accounts.add_token(store, "nobody")


def test_self_approval_is_off_until_an_admin_turns_it_on(store):
    assert not accounts.self_approval_allowed(store)
    accounts.set_self_approval(store, True)
    assert accounts.self_approval_allowed(store)
    accounts.set_self_approval(store, False)
    assert not accounts.self_approval_allowed(store)


def test_disabling_ends_sessions_at_once_and_enabling_restores_the_account(store):
    accounts.add_user(store, "ada", "admin", "ada-password-1")
    accounts.add_user(store, "ben", "reviewer", "ben-password-1")
    session, _ = accounts.start_session(store, "ben")
    token = accounts.add_token(store, "ben")
    accounts.set_disabled(store, "ben", True)
    assert accounts.session_user(store, session) is None
    assert accounts.token_user(store, token) is None
    accounts.set_disabled(store, "ben", False)
    assert accounts.session_user(store, session) is None  # ended, not paused
    assert accounts.token_user(store, token).name == "ben"  # a token comes back with it
    with pytest.raises(InputError, match="last enabled admin"):
        accounts.set_disabled(store, "ada", True)
    with pytest.raises(InputError, match="no account"):
        accounts.set_disabled(store, "nobody", True)


def test_revoking_tokens_stops_each_of_them(store):
    accounts.add_user(store, "bot", "author", "bot-password-1")
    tokens = [accounts.add_token(store, "bot", f"t{n}") for n in range(3)]
    assert accounts.revoke_tokens(store, "bot") == 3
    assert all(accounts.token_user(store, t) is None for t in tokens)
    assert accounts.token_count(store, "bot") == 0
    assert accounts.revoke_tokens(store, "bot") == 0
