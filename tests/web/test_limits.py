"""Request size limits, security headers, the Host check and the page shell."""

from __future__ import annotations

import asyncio
import re

from fastapi.testclient import TestClient

from plateflow.web.app import STATIC_DIR, create_app


def test_declared_oversize_body_is_refused_before_reading(store_path):
    client = TestClient(create_app(store_path=store_path, max_body_bytes=1000))
    response = client.post("/api/layout/import", content=b"x" * 2000,
                           headers={"content-type": "application/json"})
    assert response.status_code == 413
    assert response.json()["error"]["kind"] == "InputError"
    assert "larger than" in response.json()["error"]["message"]


def test_streamed_body_without_length_is_cut_at_the_limit(store_path):
    from plateflow.web.limits import BodySizeLimit

    seen: list[bytes] = []

    async def app(scope, receive, send):
        while True:
            message = await receive()
            seen.append(message.get("body", b""))
            if not message.get("more_body"):
                break
        await send({"type": "http.response.start", "status": 200, "headers": []})
        await send({"type": "http.response.body", "body": b"ok"})

    chunks = [{"type": "http.request", "body": b"y" * 400, "more_body": True}] * 5
    sent: list[dict] = []

    async def receive():
        return chunks.pop(0)

    async def send(message):
        sent.append(message)

    scope = {"type": "http", "headers": [(b"content-type", b"application/json")]}
    asyncio.run(BodySizeLimit(app, max_bytes=1000)(scope, receive, send))
    assert sent[0]["status"] == 413
    assert sum(map(len, seen)) <= 1000


def test_security_headers_on_page_api_and_errors(client):
    for response in (client.get("/"), client.get("/api/options"),
                     client.post("/api/layout/import", json={"csv": ""})):
        csp = response.headers["content-security-policy"]
        assert "script-src 'self'" in csp and "unsafe-inline" not in csp
        assert response.headers["x-content-type-options"] == "nosniff"


def test_host_header_is_checked_when_serving_on_loopback(store_path):
    client = TestClient(create_app(store_path=store_path, allowed_hosts=["127.0.0.1"]),
                        base_url="http://127.0.0.1")
    assert client.get("/api/options").status_code == 200
    assert client.get("/api/options", headers={"host": "attacker.example"}).status_code == 400


def test_page_loads_only_local_assets_and_never_uses_inner_html():
    html = (STATIC_DIR / "index.html").read_text(encoding="utf-8")
    for url in re.findall(r'(?:src|href)="([^"]+)"', html):
        assert url.startswith(("/static/", "data:")), url
    scripts = sorted((STATIC_DIR / "js").glob("*.js"))
    assert scripts
    for path in scripts:
        script = path.read_text(encoding="utf-8")
        code = re.sub(r"/\*.*?\*/|//[^\n]*", "", script, flags=re.S)  # comments may name them
        assert ".innerHTML" not in code and "outerHTML" not in code, path.name
        assert "insertAdjacentHTML" not in code and "document.write" not in code, path.name
        assert "http://" not in script and "https://" not in script, path.name


def test_the_page_loads_every_script_once_and_core_first():
    html = (STATIC_DIR / "index.html").read_text(encoding="utf-8")
    loaded = re.findall(r'<script src="/static/js/([^"]+)" defer></script>', html)
    on_disk = sorted(p.name for p in (STATIC_DIR / "js").glob("*.js"))
    assert sorted(loaded) == on_disk  # a file left out would fail only when its code runs
    assert len(set(loaded)) == len(loaded)
    assert loaded[0] == "core.js"  # the shared state and helpers every other script uses


def test_options_name_providers_but_never_send_keys(store_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-secret-123")
    client = TestClient(create_app(store_path=store_path))  # the key is there at start
    data = client.get("/api/options")
    assert "sk-test-secret-123" not in data.text
    openai = next(p for p in data.json()["parsers"] if p["id"].startswith("openai:"))
    assert openai["available"] is True
    assert data.json()["defaults"] == {"parser": "rules", "validator": "rules", "attempts": 3}


def test_a_cross_site_form_post_cannot_start_or_approve_anything(client):
    # An HTML form on another site can only send form or text bodies, never JSON.
    for path in ("/api/translate", "/api/runs/x/approve"):
        for kind in ("text/plain", "application/x-www-form-urlencoded"):
            response = client.post(path, content=b'{"text": "Add 1 uL.", "by": "x"}',
                                   headers={"content-type": kind})
            assert response.status_code == 422, (path, kind)
