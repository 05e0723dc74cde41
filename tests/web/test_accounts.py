"""A shared server: login, roles on every route, CSRF, API tokens, the first-admin rule."""

from __future__ import annotations

import re

import pytest

pytest.importorskip("argon2")

from accounts_fixtures import (  # noqa: E402
    FAST_HASH,
    PASSWORDS,
    add_accounts,
    csrf,
    login,
    make_run,
)

from plateflow.store import RunStore, accounts  # noqa: E402
from plateflow.web.access import ACCESS, app_routes, rule_key  # noqa: E402


@pytest.fixture(autouse=True)
def fast_hashes(monkeypatch):
    monkeypatch.setattr(accounts, "HASHER_OPTIONS", FAST_HASH)


@pytest.fixture
def shared(store_path):
    """A TestClient of a server with accounts, and its store (four accounts in it)."""
    from fastapi.testclient import TestClient

    from plateflow.web.app import create_app

    store = RunStore(store_path)
    add_accounts(store)
    with TestClient(create_app(store_path=store_path, accounts=True)) as client:
        yield client, store


def _concrete(template: str) -> str:
    return re.sub(r"\{[^}]+\}", "x1", template)


def test_every_route_has_an_access_rule(shared):
    client, _ = shared
    routes = app_routes(client.app)
    assert len(routes) > 30  # the walk found the routers' routes, not only the app's own
    missing = [f"{m} {p}" for m, p in routes if rule_key(m, p) not in ACCESS]
    assert not missing, f"routes without an access rule in web/access.py: {missing}"


def test_anonymous_is_refused_everywhere_but_login_and_static(shared):
    client, _ = shared
    client.cookies.clear()
    checked = 0
    for method, template in app_routes(client.app):
        if ACCESS[rule_key(method, template)] == "public":
            continue
        path = _concrete(template)
        response = client.request(method, path, json={} if method == "POST" else None,
                                  follow_redirects=False)
        if template in ("/", "/audit", "/admin"):  # a page: the browser is sent to the login form
            assert response.status_code == 303 and response.headers["location"] == "/login"
        else:
            assert response.status_code == 401, (method, path, response.text)
            if method != "HEAD":
                assert "sign in" in response.json()["error"]["message"]
        checked += 1
    assert checked > 25
    assert client.get("/login").status_code == 200
    assert client.get("/static/app.css").status_code == 200
    assert client.get("/api/me").json() == {"accounts": True, "name": None, "role": None}
    # A path no rule names is no endpoint, for anyone.
    assert client.get("/api/not-a-route").status_code == 401


def test_login_sets_safe_cookies_and_logout_ends_the_session(shared):
    client, store = shared
    response = login(client, "ann")
    assert response.status_code == 200 and response.json() == {"name": "ann", "role": "author"}
    cookies = response.headers.get_list("set-cookie")
    session = next(c for c in cookies if c.startswith("pf_session="))
    assert "HttpOnly" in session and "SameSite=strict" in session.replace("Strict", "strict")
    assert "Secure" not in session  # plain http here; see the https test below
    token_cookie = next(c for c in cookies if c.startswith("pf_csrf="))
    assert "HttpOnly" not in token_cookie  # the page's script must read it
    assert client.get("/api/me").json()["name"] == "ann"
    assert client.get("/api/runs").status_code == 200
    kept = client.cookies.get("pf_session")
    assert client.post("/api/logout", headers=csrf(client)).status_code == 200
    client.cookies.set("pf_session", kept)  # a copied cookie is dead after logout
    assert client.get("/api/runs").status_code == 401
    assert accounts.session_user(store, kept) is None


def test_cookies_are_secure_behind_tls(store_path):
    from fastapi.testclient import TestClient

    from plateflow.web.app import create_app

    add_accounts(RunStore(store_path))
    with TestClient(create_app(store_path=store_path, accounts=True),
                    base_url="https://lab.example") as client:
        response = login(client, "ann")
        assert response.status_code == 200
        assert all("Secure" in c for c in response.headers.get_list("set-cookie"))


def test_wrong_password_and_unknown_name_say_the_same(shared):
    client, _ = shared
    wrong = login(client, "ann", "not-her-password")
    nobody = login(client, "nobody", "whatever-password")
    assert wrong.status_code == nobody.status_code == 401
    assert wrong.json() == nobody.json()
    assert client.get("/api/runs").status_code == 401


@pytest.mark.parametrize("header", [None, "wrong-token"])
def test_state_changes_without_the_csrf_token_are_refused(shared, header):
    client, store = shared
    make_run(store, "run-csrf", "ann")
    assert login(client, "rex").status_code == 200
    headers = {} if header is None else {"x-csrf-token": header}
    for path, body in (("/api/layout/empty", {"size": 96}),
                       ("/api/runs/run-csrf/reject", {"run_id": "run-csrf", "reason": "no"}),
                       ("/api/logout", None)):
        response = client.post(path, json=body, headers=headers)
        assert response.status_code == 403, path
        assert "CSRF" in response.json()["error"]["message"]
    # The login page's cookie is checked too (a login CSRF cannot sign a victim in).
    client.cookies.clear()
    client.get("/login")
    refused = client.post("/api/login", json={"name": "rex", "password": PASSWORDS["rex"]},
                          headers=headers)
    assert refused.status_code == 403
    # With the right token the same request goes through.
    assert login(client, "rex").status_code == 200
    assert client.post("/api/layout/empty", json={"size": 96},
                       headers=csrf(client)).status_code == 200


def test_roles_each_see_what_they_may(shared):
    client, store = shared
    make_run(store, "run-roles", "ann")
    login(client, "ann")
    assert client.get("/api/runs/run-roles").status_code == 200
    for path in ("/api/audit", "/api/audit.csv", "/api/admin/users"):
        denied = client.get(path)
        assert denied.status_code == 403 and "ann is author" in denied.json()["error"]["message"]
    login(client, "rex")
    assert client.get("/api/audit").status_code == 200
    assert client.get("/audit").status_code == 200
    assert client.get("/admin").status_code == 403
    assert client.get("/api/admin/users").status_code == 403
    assert client.post("/api/admin/users", json={"name": "eve", "password": "x" * 12},
                       headers=csrf(client)).status_code == 403
    login(client, "ada")
    assert "Add an account" in client.get("/admin").text
    users = {u["name"]: u["role"] for u in client.get("/api/admin/users").json()["users"]}
    assert users == {"ada": "admin", "ann": "author", "rex": "reviewer", "rae": "reviewer"}
    added = client.post("/api/admin/users", json={"name": "eve", "role": "reviewer",
                                                  "password": "eve-password-1"},
                        headers=csrf(client))
    assert added.status_code == 201
    assert login(client, "eve", "eve-password-1").json()["role"] == "reviewer"


def test_an_api_token_works_without_cookie_or_csrf_and_is_stored_hashed(shared):
    client, store = shared
    login(client, "ada")
    made = client.post("/api/admin/users/rex/token", json={"label": "nightly"},
                       headers=csrf(client))
    assert made.status_code == 201
    token = made.json()["token"]
    assert token.startswith("pf_")
    client.cookies.clear()
    bearer = {"authorization": f"Bearer {token}"}
    assert client.get("/api/runs", headers=bearer).status_code == 200
    assert client.post("/api/layout/empty", json={"size": 96},
                       headers=bearer).status_code == 200  # no CSRF: not a browser's cookie
    assert client.get("/api/admin/users", headers=bearer).status_code == 403  # rex's role
    assert client.get("/api/runs", headers={"authorization": "Bearer pf_wrong"}
                      ).status_code == 401
    with store.connect() as db:
        stored = [r[0] for r in db.execute("SELECT token_sha256 FROM api_tokens")]
    assert token not in stored and accounts.sha256(token) in stored


def test_single_user_mode_has_no_login(client):
    assert client.get("/api/me").json() == {"accounts": False, "name": None, "role": None}
    assert client.get("/api/runs").status_code == 200
    assert client.post("/api/layout/empty", json={"size": 96}).status_code == 200
    assert client.post("/api/login", json={"name": "a", "password": "b"}).status_code == 404


def test_serving_on_a_shared_address_needs_the_first_admin(home, tmp_path):
    from typer.testing import CliRunner

    from plateflow.cli.main import app

    store = tmp_path / "lab.sqlite"
    runner = CliRunner()
    refused = runner.invoke(app, ["serve", "--host", "0.0.0.0", "--store", str(store)])
    assert refused.exit_code == 2
    message = refused.output.strip()
    assert message.count("\n") == 0, message  # one line
    assert "no admin" in message and f"plateflow users add NAME --role admin --store {store}" \
        in message
    no_accounts = runner.invoke(app, ["serve", "--host", "0.0.0.0", "--no-accounts",
                                      "--store", str(store)])
    assert no_accounts.exit_code == 2 and "without accounts" in no_accounts.output
    added = runner.invoke(app, ["users", "add", "ada", "--role", "admin", "--password-stdin",
                                "--store", str(store)], input="ada-admin-secret\n")
    assert added.exit_code == 0, added.output
    listed = runner.invoke(app, ["users", "list", "--store", str(store)])
    assert "ada" in listed.output and "admin" in listed.output
    token = runner.invoke(app, ["users", "token", "ada", "--store", str(store)])
    assert token.exit_code == 0 and token.output.startswith("pf_")
    assert accounts.token_user(RunStore(store), token.output.splitlines()[0]).name == "ada"
    short = runner.invoke(app, ["users", "add", "bo", "--password-stdin", "--store",
                                str(store)], input="short\n")
    assert short.exit_code == 2 and "at least" in short.output
    last = runner.invoke(app, ["users", "disable", "ada", "--store", str(store)])
    assert last.exit_code == 2 and "last enabled admin" in last.output
    revoked = runner.invoke(app, ["users", "revoke-tokens", "ada", "--store", str(store)])
    assert revoked.exit_code == 0 and "1 API token(s) of ada revoked" in revoked.output
    assert accounts.token_user(RunStore(store), token.output.splitlines()[0]) is None


def test_repeated_failed_sign_ins_lock_the_name_for_a_while(shared, monkeypatch):
    from plateflow.web import api_auth

    client, store = shared
    monkeypatch.setattr(api_auth, "MAX_FAILED_LOGINS", 3)
    for _ in range(3):
        assert login(client, "rex", "guessed-password").status_code == 401
    locked = login(client, "rex")  # even the right password waits
    assert locked.status_code == 429 and "too many failed sign-ins as rex" in locked.text
    assert int(locked.headers["retry-after"]) > 0
    assert login(client, "ann").status_code == 200  # other names are not locked
    with store.write() as db:  # the window passes
        db.execute("UPDATE audit_events SET at = '2000-01-01T00:00:00+00:00'")
    assert login(client, "rex").status_code == 200


def test_translation_limits_count_accounts_not_the_proxys_address(store_path):
    from functools import partial

    import web_workers
    from fastapi.testclient import TestClient

    from plateflow.web.app import create_app

    add_accounts(RunStore(store_path))
    app = create_app(store_path=store_path, accounts=True, per_client=1, max_jobs=2)
    app.state.translation_work = partial(web_workers.sleeper, seconds=2)
    with TestClient(app) as client:  # every request comes from the same address
        body = {"text": "Add 50 µL of buffer to each well."}
        login(client, "ann")
        assert client.post("/api/translate", json=body, headers=csrf(client)).status_code == 202
        second = client.post("/api/translate", json=body, headers=csrf(client))
        assert second.status_code == 429
        login(client, "rex")
        assert client.post("/api/translate", json=body, headers=csrf(client)).status_code == 202


def test_a_typed_name_cannot_sign_in_a_store_with_accounts(shared, store_path):
    from typer.testing import CliRunner

    from plateflow.cli.main import app
    from plateflow.store import audit

    _, store = shared
    make_run(store, "run-cli", "ann")
    result = CliRunner().invoke(app, ["runs", "approve", "run-cli", "--by", "rex", "--store",
                                      str(store_path)])
    assert result.exit_code == 2
    assert "has accounts: a typed name cannot sign here" in result.output
    assert audit.signoffs(store, "run-cli") == [] and store.approvals("run-cli") == []
