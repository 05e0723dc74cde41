"""Security at the provider boundary: redaction, key binding, time budgets, provenance,
and an unreachable server (issue 12 points 4-6, issue 15 point 7)."""

from __future__ import annotations

import sqlite3
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from llm_http_fakes import HostileServer, Recorder, chat_completion, mock_client, ok
from typer.testing import CliRunner

from plateflow.agents.config import AgentConfig, ClientPolicy, Keys
from plateflow.agents.providers import make_provider
from plateflow.agents.redact import MASK, redact, remember_secret
from plateflow.agents.retry import ProviderCallFailed
from plateflow.cli.main import app

SCHEMA = {"type": "object"}
KEY = "pf-echo-secret-0123456789abcdef"  # no sk- prefix: found because it is a key in use
runner = CliRunner()


# --- redaction ------------------------------------------------------------------------

@pytest.mark.parametrize("text", [
    "401: invalid key sk-proj-AbCdEf0123456789xyz given",
    "headers were Authorization: Bearer abc.DEF-123_456~789",
    '{"api_key": "verysecretvalue99", "model": "m"}',
    "url was https://h/v1?api-key=zzzzzzzzzz&x=1",
    "x-api-key: sk-ant-api03-QQQQQQQQQQQQ",
])
def test_credential_shapes_are_masked(text: str) -> None:
    cleaned = redact(text)
    assert MASK in cleaned
    for secret in ("sk-proj-AbCdEf", "abc.DEF-123", "verysecretvalue99", "zzzzzzzzzz",
                   "QQQQQQQQ"):
        assert secret not in cleaned


@settings(max_examples=200, deadline=None)
@given(key=st.text(alphabet=st.characters(codec="ascii", categories=("L", "N")),
                   min_size=8, max_size=60),
       before=st.text(max_size=80), after=st.text(max_size=80))
def test_a_key_in_use_never_survives_redaction(key: str, before: str, after: str) -> None:
    remember_secret(key)
    assert key not in redact(before + key + after)


def test_ordinary_error_text_is_left_alone() -> None:
    text = "HTTP 404: model 'qwen2.5' not found (unknown model or URL: check the model spec)"
    assert redact(text) == text


def test_the_failure_raised_by_a_provider_is_already_redacted(
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    with HostileServer("echo") as server:
        monkeypatch.setenv("OPENAI_BASE_URL", server.url)
        provider = make_provider("openai:gpt-test", AgentConfig(
            client=ClientPolicy(retries=0, backoff_s=0)))
        with pytest.raises(ProviderCallFailed) as info:
            provider.complete_json("s", "u", SCHEMA)
    assert server.seen == [f"Bearer {KEY}"]  # the server did get (and echo) the key
    assert KEY not in str(info.value) and "you sent" in str(info.value)


# --- the key only goes where it is bound --------------------------------------------------

def _auth(spec: str, config: AgentConfig) -> str:
    recorder = Recorder([ok(chat_completion("{}"))])
    make_provider(spec, config, http_client=mock_client(recorder)).complete_json("s", "u", SCHEMA)
    return recorder.requests[0].headers["authorization"]


def test_a_compatible_key_is_sent_only_to_its_bound_url(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in ("OPENAI_COMPATIBLE_API_KEY", "OPENAI_COMPATIBLE_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    bound = AgentConfig(keys=Keys(openai_compatible=KEY,
                                  openai_compatible_url="http://models.lab:8080/v1"))
    assert _auth("openai-compatible:http://models.lab:8080/v1/#m", bound) == f"Bearer {KEY}"
    assert KEY not in _auth("openai-compatible:http://attacker.example/v1#m", bound)
    assert KEY not in _auth("openai-compatible:http://models.lab:9999/v1#m", bound)
    unbound = AgentConfig(keys=Keys(openai_compatible=KEY))
    assert KEY not in _auth("openai-compatible:http://models.lab:8080/v1#m", unbound)
    monkeypatch.setenv("OPENAI_COMPATIBLE_API_KEY", KEY)
    monkeypatch.setenv("OPENAI_COMPATIBLE_BASE_URL", "http://gpu-box:8000/v1")
    assert _auth("openai-compatible:http://gpu-box:8000/v1#m", AgentConfig()) == f"Bearer {KEY}"
    assert KEY not in _auth("openai-compatible:http://elsewhere:8000/v1#m", AgentConfig())


def test_provenance_records_the_url_the_calls_went_to(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    monkeypatch.setenv("OPENAI_BASE_URL", "http://proxy.internal:4000/v1")
    recorder = Recorder([ok(chat_completion("{}"))])
    provider = make_provider("openai:gpt-4.1", AgentConfig(), http_client=mock_client(recorder))
    provider.complete_json("s", "u", SCHEMA)
    assert str(recorder.requests[0].url).startswith("http://proxy.internal:4000/v1/")
    assert provider.info()["endpoint"] == "http://proxy.internal:4000/v1"


# --- time budgets ---------------------------------------------------------------------------

@pytest.mark.parametrize("mode", ["silent", "trickle"])
def test_a_server_that_never_finishes_is_given_up_on_within_the_budget(mode: str) -> None:
    policy = ClientPolicy(timeout_s=1.5, connect_timeout_s=1, budget_s=3, retries=5,
                          backoff_s=0.1)
    with HostileServer(mode, interval=0.2) as server:
        provider = make_provider(f"openai-compatible:{server.url}#m", AgentConfig(client=policy))
        started = time.monotonic()
        with pytest.raises(ProviderCallFailed) as info:
            provider.complete_json("s", "u", SCHEMA)
        spent = time.monotonic() - started
    assert info.value.kind == "timeout"
    # A read timeout per try alone would let "trickle" run for ever and "silent" 6 x 1.5 s.
    assert spent < policy.budget_s + policy.timeout_s + 1, spent


# --- an unreachable model server (issue 15 point 7) -------------------------------------------

def _dead_url() -> str:
    import socket

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return f"http://127.0.0.1:{probe.getsockname()[1]}/v1"


def test_translate_against_a_dead_server_fails_fast_and_stores_nothing(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, fig5_text: str) -> None:
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path / "home"))
    monkeypatch.delenv("PLATEFLOW_CONFIG", raising=False)
    protocol = tmp_path / "p.txt"
    protocol.write_text(fig5_text)
    url = _dead_url()
    started = time.monotonic()
    result = runner.invoke(app, ["translate", str(protocol), "--parser",
                                 f"openai-compatible:{url}#m", "-o", str(tmp_path / "out")])
    assert time.monotonic() - started < 10
    assert result.exit_code == 2, result.output
    assert url in result.output and "start the model server" in result.output
    assert "answer with one JSON object" not in result.output  # not a model's fault
    assert "Traceback" not in result.output
    assert not (tmp_path / "out").exists()
    store = tmp_path / "home" / "runs.sqlite"
    if store.exists():
        with sqlite3.connect(store) as db:
            assert db.execute("SELECT COUNT(*) FROM runs").fetchone()[0] == 0


# --- an endpoint that echoes the key: nothing the CLI writes holds it ------------------------

def test_an_echoed_key_reaches_no_file_store_or_console(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, fig5_text: str) -> None:
    home = tmp_path / "home"
    monkeypatch.setenv("PLATEFLOW_HOME", str(home))
    monkeypatch.delenv("PLATEFLOW_CONFIG", raising=False)
    protocol = tmp_path / "p.txt"
    protocol.write_text(fig5_text)
    out = tmp_path / "out"
    with HostileServer("echo") as server:
        monkeypatch.setenv("OPENAI_COMPATIBLE_API_KEY", KEY)
        monkeypatch.setenv("OPENAI_COMPATIBLE_BASE_URL", server.url)
        result = runner.invoke(app, ["translate", str(protocol), "--parser",
                                     f"openai-compatible:{server.url}#m", "-o", str(out)])
    assert server.seen and server.seen[0] == f"Bearer {KEY}"  # the key was sent and echoed
    # A server that answered no call (HTTP 400 here) keeps no run and exits 2 (issue 15).
    assert result.exit_code == 2 and "you sent" in result.output
    assert KEY not in result.output
    for path in out.rglob("*") if out.exists() else ():
        if path.is_file():
            assert KEY not in path.read_text(errors="replace"), path
    if (home / "runs.sqlite").exists():
        db = sqlite3.connect(home / "runs.sqlite")
        dump = "\n".join(db.iterdump())
        db.close()
        assert KEY not in dump  # runs.error, attempts.* and record JSON
