"""`plateflow serve` keeps idle connections open longer than its clients and proxies do.

uvicorn's default (5 s) equals httpx's own keep-alive expiry: under load a poll was sent on
a connection the server was closing ("Server disconnected", seen once in 400 translations
of the PostgreSQL load bench).  The server must be the side that waits longer.
"""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

uvicorn = pytest.importorskip("uvicorn")
pytest.importorskip("fastapi")

from plateflow.cli.cmd_serve import KEEP_ALIVE_S  # noqa: E402
from plateflow.cli.main import app  # noqa: E402

HTTPX_KEEPALIVE_EXPIRY_S = 5.0
NGINX_UPSTREAM_KEEPALIVE_S = 60.0


@pytest.mark.parametrize("processes", ["1", "2"])
def test_serve_outlasts_client_and_proxy_keep_alive(monkeypatch, tmp_path, processes):
    calls = []
    monkeypatch.setenv("PLATEFLOW_SERVE_SETTINGS", "")  # serve --processes sets it: restore
    monkeypatch.setattr(uvicorn, "run", lambda *a, **kw: calls.append(kw))
    result = CliRunner().invoke(app, ["serve", "--port", "0", "--processes", processes,
                                      "--store", str(tmp_path / "runs.sqlite")])
    assert result.exit_code == 0, result.output
    assert len(calls) == 1
    assert calls[0]["timeout_keep_alive"] == KEEP_ALIVE_S
    assert max(HTTPX_KEEPALIVE_EXPIRY_S, NGINX_UPSTREAM_KEEPALIVE_S) < KEEP_ALIVE_S
