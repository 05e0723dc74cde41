"""Issue 15 point 7: a model server that answers no call is a setup problem.

It fails fast with one line naming the URL, the CLI exits with the usage/environment code
(2), and the run store keeps nothing as a translation outcome.  A server that answered at
least once (a bad reply, then an outage) still gives a recorded, failed run.
"""

from __future__ import annotations

import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest
from typer.testing import CliRunner

from plateflow.agents.base import CallRecord
from plateflow.agents.parser_agent import ParseOutcome
from plateflow.cli.main import app
from plateflow.errors import ModelServerError
from plateflow.loop import translate
from plateflow.store import RunStore

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "elisa_kit_manual.txt"
TEXT = "A short test protocol\n\nAdd 50 µL of buffer to each well.\nRead at 450 nm.\n"


class _Agent:
    """A parser whose calls are scripted outcomes (no model, no network)."""

    name = "scripted"
    deterministic = False

    def __init__(self, *outcomes: ParseOutcome) -> None:
        self.outcomes = list(outcomes)

    def parse(self, text, layout, *, feedback="", previous=None) -> ParseOutcome:  # noqa: ANN001
        return self.outcomes.pop(0)

    def info(self) -> dict:
        return {"provider": "scripted", "model": "none", "endpoint": "http://127.0.0.1:9/v1"}


def _dead(error: str = "scripted: connection after 3 tries: refused",
          kind: str = "connection") -> ParseOutcome:
    return ParseOutcome(error=error, fatal=True, calls=[
        CallRecord(purpose="parse", spec="scripted", error=error, error_kind=kind)])


@pytest.mark.parametrize("error, kind", [
    ("scripted: connection after 3 tries: Connection reset by peer", "connection"),
    ("scripted: fatal: HTTP 404: not found (unknown model or URL: check the model spec)",
     "fatal"),
    ("scripted: fatal: HTTP 401: (the API key was refused)", "fatal"),
])
def test_no_answer_at_all_raises_and_keeps_no_run(tmp_path, error: str, kind: str) -> None:
    store = RunStore(tmp_path / "runs.sqlite")
    with pytest.raises(ModelServerError) as caught:
        translate(TEXT, None, "bioforge", parser=_Agent(_dead(error, kind)), store=store)
    message = str(caught.value)
    assert "http://127.0.0.1:9/v1" in message and error in message
    assert caught.value.exit_code == 2
    assert store.list_runs() == []


@pytest.mark.parametrize("kind", ["timeout", "server", "rate_limit"])
def test_a_server_that_is_there_but_slow_or_failing_gives_a_recorded_run(tmp_path,
                                                                         kind: str) -> None:
    """A timeout, a 5xx or a rate limit comes from a running server: an outcome."""
    store = RunStore(tmp_path / "runs.sqlite")
    record = translate(TEXT, None, "bioforge", store=store,
                       parser=_Agent(_dead(f"scripted: {kind} after 2 tries", kind)))
    assert record.outcome == "final fail" and [r.id for r in store.list_runs()] == [record.id]


def test_a_server_that_answered_once_gives_a_recorded_failed_run(tmp_path) -> None:
    answered = ParseOutcome(error="the reply is not JSON", calls=[
        CallRecord(purpose="parse", spec="scripted", reply="hello", model="m-1",
                   problem="the reply is not JSON")])
    store = RunStore(tmp_path / "runs.sqlite")
    record = translate(TEXT, None, "bioforge", parser=_Agent(answered, _dead()), store=store)
    assert record.outcome == "final fail" and len(record.attempts) == 2
    assert [r.id for r in store.list_runs()] == [record.id]
    fix = record.attempts[1].findings[0].fix
    assert "JSON" not in fix and "server" in fix  # no advice meant for the model


class _Server:
    """A local HTTP server that answers every request with ``status`` (not a model)."""

    def __init__(self, status: int) -> None:
        code = status

        class Handler(BaseHTTPRequestHandler):
            def _answer(self) -> None:
                self.send_response(code)
                self.send_header("content-type", "application/json")
                self.end_headers()
                self.wfile.write(b'{"error": {"message": "no such route", "type": "x"}}')

            do_GET = do_POST = _answer  # noqa: N815

            def log_message(self, *args) -> None:  # noqa: ANN002
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def close(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()


@pytest.mark.parametrize("status", [404, 401])
def test_the_cli_fails_fast_with_the_url_exit_2_and_stores_nothing(tmp_path,
                                                                   status: int) -> None:
    pytest.importorskip("openai")
    server = _Server(status)
    store = tmp_path / "runs.sqlite"
    try:
        started = time.monotonic()
        result = CliRunner().invoke(app, [
            "translate", str(EXAMPLE), "-o", str(tmp_path / "out"), "--store", str(store),
            "--parser", f"openai-compatible:{server.url}#some-model", "-q"])
        waited = time.monotonic() - started
    finally:
        server.close()
    assert result.exit_code == 2, result.output
    errors = [line for line in result.output.splitlines() if line.startswith("error:")]
    assert len(errors) == 1 and server.url in errors[0], result.output
    assert f"HTTP {status}" in errors[0] and "Traceback" not in result.output
    assert waited < 30  # no retries of a refusal
    assert RunStore(store).list_runs() == []
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").rglob("*.json"))
