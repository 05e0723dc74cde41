"""HTTP-level fakes for the provider tests: canned server responses, real SDK code.

``mock_client`` returns an ``httpx2.Client`` (the HTTP library the installed openai
and anthropic SDKs use) whose transport answers from a list of handlers, so the
official SDK builds, sends and decodes every request for real.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

import httpx2

Handler = Callable[[httpx2.Request], httpx2.Response]


def chat_completion(content: str | None, *, finish: str = "stop", model: str = "m-2026-01",
                    refusal: str | None = None, usage: bool = True) -> dict[str, Any]:
    message: dict[str, Any] = {"role": "assistant", "content": content}
    if refusal is not None:
        message["refusal"] = refusal
    body: dict[str, Any] = {"id": "chatcmpl-1", "object": "chat.completion", "created": 0,
                            "model": model, "choices": [{"index": 0, "message": message,
                                                         "finish_reason": finish}]}
    if usage:
        body["usage"] = {"prompt_tokens": 120, "completion_tokens": 30, "total_tokens": 150}
    return body


def anthropic_message(blocks: list[dict[str, Any]], *, stop: str = "tool_use",
                      model: str = "claude-test-2026") -> dict[str, Any]:
    return {"id": "msg_1", "type": "message", "role": "assistant", "model": model,
            "content": blocks, "stop_reason": stop, "stop_sequence": None,
            "usage": {"input_tokens": 200, "output_tokens": 40}}


def status(code: int, message: str = "error", headers: dict[str, str] | None = None
           ) -> Handler:
    return lambda request: httpx2.Response(code, json={"error": {"message": message,
                                                                 "type": "error"}},
                                           headers=headers or {})


def ok(body: dict[str, Any]) -> Handler:
    return lambda request: httpx2.Response(200, json=body)


def raw(code: int, text: str, content_type: str = "application/json") -> Handler:
    return lambda request: httpx2.Response(code, text=text,
                                           headers={"content-type": content_type})


def raises(exc: Exception) -> Handler:
    def handler(request: httpx2.Request) -> httpx2.Response:
        raise exc
    return handler


class Recorder:
    """Serves the handlers in order and keeps every request the SDK sent."""

    def __init__(self, handlers: list[Handler]) -> None:
        self.handlers = handlers
        self.requests: list[httpx2.Request] = []

    def __call__(self, request: httpx2.Request) -> httpx2.Response:
        self.requests.append(request)
        if not self.handlers:
            raise AssertionError("the fake server got more requests than scripted")
        return self.handlers.pop(0)(request)

    def body(self, index: int = -1) -> dict[str, Any]:
        return json.loads(self.requests[index].content)


def mock_client(recorder: Recorder) -> httpx2.Client:
    return httpx2.Client(transport=httpx2.MockTransport(recorder))


class FakeChatServer:
    """A real HTTP server on 127.0.0.1 that answers chat completions from a script.

    Each scripted item is a reply content string (or dict, sent as JSON text) or an int
    HTTP status to fail with.  For CLI tests: the CLI builds its own provider from a
    spec string, so the replies must come over the network.  Scripted, not a model.
    """

    def __init__(self, replies: list[Any]) -> None:
        import threading
        from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

        script = list(replies)
        bodies: list[dict[str, Any]] = []
        self.bodies = bodies

        class Handler(BaseHTTPRequestHandler):
            def do_GET(self) -> None:  # noqa: N802 - http.server API
                self._send(200, {"object": "list", "data": [{"id": "scripted"}]})

            def do_POST(self) -> None:  # noqa: N802 - http.server API
                length = int(self.headers.get("content-length", 0))
                bodies.append(json.loads(self.rfile.read(length) or b"{}"))
                item = script.pop(0) if script else 500
                if isinstance(item, int):
                    self._send(item, {"error": {"message": "scripted failure"}})
                    return
                content = item if isinstance(item, str) else json.dumps(item)
                self._send(200, chat_completion(content, model="scripted-server"))

            def _send(self, code: int, payload: dict[str, Any]) -> None:
                data = json.dumps(payload).encode()
                self.send_response(code)
                self.send_header("content-type", "application/json")
                self.send_header("content-length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def log_message(self, *args: Any) -> None:
                pass

        self._server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self._server.server_address[1]}/v1"

    def __enter__(self) -> FakeChatServer:
        self._thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self._server.shutdown()
        self._server.server_close()


class HostileServer:
    """A loopback HTTP server that misbehaves in one scripted way, for the security tests.

    ``mode``:
      * ``"echo"``: answers 400 with an error body quoting the request's headers (the
        Authorization header included), as a debugging proxy does;
      * ``"silent"``: accepts the connection and reads the request, never answers;
      * ``"trickle"``: sends the status line and headers, then one body byte every
        ``interval`` seconds, for ever.
    ``seen`` keeps the Authorization header of every request.
    """

    def __init__(self, mode: str, interval: float = 0.3) -> None:
        import threading
        import time
        from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

        seen: list[str] = []
        self.seen = seen
        stop = threading.Event()
        self._stop = stop

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 - http.server API
                length = int(self.headers.get("content-length", 0))
                self.rfile.read(length)
                seen.append(self.headers.get("authorization", ""))
                if mode == "echo":
                    echoed = "; ".join(f"{k}: {v}" for k, v in self.headers.items())
                    data = json.dumps({"error": {"message": f"bad request, you sent {echoed}",
                                                 "type": "invalid_request"}}).encode()
                    self.send_response(400)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                    return
                if mode == "trickle":
                    self.send_response(200)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", "1000000")
                    self.end_headers()
                    while not stop.wait(interval):
                        try:
                            self.wfile.write(b" ")
                            self.wfile.flush()
                        except OSError:
                            return
                    return
                stop.wait(60)  # silent: hold the connection, answer nothing

            def log_message(self, *args: Any) -> None:
                pass

        self._server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self._server.daemon_threads = True
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)
        self._time = time

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self._server.server_address[1]}/v1"

    def __enter__(self) -> HostileServer:
        self._thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self._stop.set()
        self._server.shutdown()
        self._server.server_close()
