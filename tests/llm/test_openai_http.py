"""The OpenAI provider through the official SDK: success, every fault class, provenance."""

from __future__ import annotations

import json
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import httpx2
import pytest
from llm_http_fakes import Recorder, chat_completion, mock_client, ok, raises, raw, status

from plateflow.agents.config import AgentConfig, CallParams, ClientPolicy
from plateflow.agents.providers import make_provider
from plateflow.agents.retry import ProviderCallFailed
from plateflow.errors import ProviderError

SCHEMA = {"type": "object", "properties": {"a": {"type": "integer"}}}
SECRET = "sk-openai-test-never-logged-42"


def provider(recorder: Recorder, spec: str = "openai-compatible:http://fake.test/v1#smol",
             retries: int = 2):
    config = AgentConfig(call=CallParams(temperature=0.0, top_p=0.9, max_tokens=64, seed=7),
                         client=ClientPolicy(retries=retries, backoff_s=0, timeout_s=5))
    return make_provider(spec, config, http_client=mock_client(recorder),
                         sleep=lambda s: None)


def test_structured_output_request_and_reply() -> None:
    rec = Recorder([ok(chat_completion('{"a": 1}'))])
    reply = provider(rec).complete_json("SYS", "USER", SCHEMA, name="thing")
    assert reply.parsed == {"a": 1} and reply.problem() is None
    assert reply.usage is not None and reply.usage.input_tokens == 120
    assert reply.model == "m-2026-01" and reply.tries == 1
    body = rec.body()
    assert body["response_format"]["type"] == "json_schema"
    assert body["response_format"]["json_schema"]["schema"] == SCHEMA
    assert body["response_format"]["json_schema"]["name"] == "thing"
    assert (body["temperature"], body["top_p"], body["seed"], body["max_tokens"]) == \
        (0.0, 0.9, 7, 64)
    assert [m["role"] for m in body["messages"]] == ["system", "user"]
    assert str(rec.requests[0].url) == "http://fake.test/v1/chat/completions"


def test_openai_proper_uses_max_completion_tokens_and_the_key(
        monkeypatch: pytest.MonkeyPatch, caplog: pytest.LogCaptureFixture) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", SECRET)
    rec = Recorder([ok(chat_completion('{"a": 2}'))])
    with caplog.at_level("DEBUG"):
        reply = provider(rec, "openai:gpt-4.1").complete_json("s", "u", SCHEMA)
    assert reply.parsed == {"a": 2}
    assert rec.body()["max_completion_tokens"] == 64 and "max_tokens" not in rec.body()
    assert rec.requests[0].headers["authorization"] == f"Bearer {SECRET}"
    assert SECRET not in caplog.text and SECRET not in json.dumps(reply.model_dump())


def test_openai_without_key_fails_clearly(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.setenv("PLATEFLOW_CONFIG", "")
    with pytest.raises(ProviderError, match="OPENAI_API_KEY is not set"):
        provider(Recorder([]), "openai:gpt-4.1")


@pytest.mark.parametrize(("first", "kind"), [
    (status(429, "rate limited", {"retry-after": "0"}), "rate_limit"),
    (status(500, "internal"), "server"),
    (status(503, "overloaded"), "server"),
    (raises(httpx2.ConnectError("connection refused")), "connection"),
    (raises(httpx2.ReadTimeout("timed out")), "timeout"),
])
def test_transient_faults_are_retried_then_succeed(first, kind: str) -> None:
    rec = Recorder([first, first, ok(chat_completion('{"a": 3}'))])
    reply = provider(rec, retries=2).complete_json("s", "u", SCHEMA)
    assert reply.parsed == {"a": 3} and reply.tries == 3 and len(rec.requests) == 3


@pytest.mark.parametrize(("handler", "kind"), [
    (status(429, "rate limited"), "rate_limit"),
    (status(502, "bad gateway"), "server"),
    (raises(httpx2.ConnectError("connection refused")), "connection"),
    (raises(httpx2.ReadTimeout("timed out")), "timeout"),
])
def test_transient_faults_are_bounded(handler, kind: str) -> None:
    rec = Recorder([handler] * 5)
    with pytest.raises(ProviderCallFailed) as info:
        provider(rec, retries=2).complete_json("s", "u", SCHEMA)
    assert info.value.kind == kind and info.value.tries == 3 and len(rec.requests) == 3
    assert "after 3 tries" in str(info.value)


@pytest.mark.parametrize("code", [400, 401, 404])
def test_client_errors_are_not_retried(code: int) -> None:
    rec = Recorder([status(code, "nope")] * 3)
    with pytest.raises(ProviderCallFailed) as info:
        provider(rec).complete_json("s", "u", SCHEMA)
    assert len(rec.requests) == 1 and info.value.kind == "fatal" and str(code) in str(info.value)


@pytest.mark.parametrize(("body", "problem"), [
    (chat_completion('{"a": 1, "b": '), "not valid JSON"),
    (chat_completion('{"a": [1, 2', finish="length"), "cut off at the token limit"),
    (chat_completion(""), "empty"),
    (chat_completion(None), "empty"),
    (chat_completion(None, refusal="I can't help with that"), "refused"),
    (chat_completion("Sure! Here is the protocol."), "not valid JSON"),
])
def test_bad_replies_come_back_with_a_problem(body, problem: str) -> None:
    reply = provider(Recorder([ok(body)])).complete_json("s", "u", SCHEMA)
    assert reply.parsed is None or reply.refusal
    assert problem in (reply.problem() or "")


def test_fenced_json_is_accepted() -> None:
    reply = provider(Recorder([ok(chat_completion('```json\n{"a": 5}\n```'))])) \
        .complete_json("s", "u", SCHEMA)
    assert reply.parsed == {"a": 5}


def test_a_non_json_http_body_is_a_clear_failure() -> None:
    rec = Recorder([raw(200, "<html>gateway</html>", "text/html")] * 3)
    with pytest.raises(ProviderCallFailed) as info:
        provider(rec).complete_json("s", "u", SCHEMA)
    assert info.value.kind == "fatal" and "not a chat completion" in str(info.value)
    assert len(rec.requests) == 1


class _Handler(BaseHTTPRequestHandler):
    """A tiny real HTTP server: fails twice with 503, then answers."""

    hits = 0

    def do_POST(self) -> None:  # noqa: N802 - http.server API
        length = int(self.headers.get("content-length", 0))
        self.rfile.read(length)
        type(self).hits += 1
        if type(self).hits <= 2:
            payload, code = {"error": {"message": "warming up"}}, 503
        else:
            payload, code = chat_completion('{"a": 9}', model="local-srv"), 200
        data = json.dumps(payload).encode()
        self.send_response(code)
        self.send_header("content-type", "application/json")
        self.send_header("content-length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def log_message(self, *args) -> None:
        pass


def test_real_local_http_server_with_retries() -> None:
    server = ThreadingHTTPServer(("127.0.0.1", 0), _Handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        url = f"http://127.0.0.1:{server.server_address[1]}/v1"
        config = AgentConfig(client=ClientPolicy(retries=3, backoff_s=0.01, timeout_s=5))
        reply = make_provider(f"openai-compatible:{url}#local", config) \
            .complete_json("s", "u", SCHEMA)
        assert reply.parsed == {"a": 9} and reply.tries == 3 and reply.model == "local-srv"
    finally:
        server.shutdown()
        server.server_close()


def test_connection_refused_on_a_real_port() -> None:
    import socket

    from plateflow.agents.transport import ServerUnreachable

    with socket.socket() as probe:  # a port nobody listens on
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    config = AgentConfig(client=ClientPolicy(retries=1, backoff_s=0, timeout_s=2))
    url = f"http://127.0.0.1:{port}/v1"
    with pytest.raises(ServerUnreachable) as info:  # found when the provider is made
        make_provider(f"openai-compatible:{url}#m", config)
    assert url in str(info.value) and "start the model server" in str(info.value)
    assert info.value.exit_code == 2
