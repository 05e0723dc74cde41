"""OpenAI and OpenAI-compatible servers (vLLM, llama.cpp server, Ollama) via the official SDK.

The reply is constrained with structured outputs (``response_format`` of type
``json_schema``); servers that honour it (OpenAI, llama.cpp, vLLM) then return JSON
that fits the schema's shape, and the caller still validates it with pydantic.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import Any

from plateflow.agents.base import Message, Reply, Usage, decode_json
from plateflow.agents.config import AgentConfig
from plateflow.agents.retry import (
    CallBudget,
    Failure,
    ProviderCallFailed,
    call_with_retries,
    classify_status,
)
from plateflow.agents.spec import ProviderSpec
from plateflow.agents.transport import check_reachable, endpoint_of, sdk_http_client
from plateflow.errors import ProviderError

# Local servers accept any key; the SDK insists on one being set.
_PLACEHOLDER_KEY = "not-needed"

UNSUPPORTED_FORMAT = "the server rejects this response_format"

# How to ask for schema-constrained JSON, in order of preference: OpenAI's structured
# outputs, then llama.cpp's json_object-with-schema (llama-cpp-python's server knows
# only that one).
FORMATS = ("json_schema", "json_object")


def classify_openai_error(exc: BaseException) -> Failure | None:
    """Map an ``openai`` SDK exception to a retry decision."""
    import openai

    if isinstance(exc, openai.APITimeoutError):
        return Failure("timeout", str(exc) or "request timed out")
    if isinstance(exc, openai.APIConnectionError):
        cause = exc.__cause__ or exc.__context__
        detail = f"{exc} ({cause})" if cause else str(exc)
        return Failure("connection", detail)
    if isinstance(exc, openai.APIStatusError):
        if "response_format" in str(exc.message):
            # The server does not take this way of asking for JSON: retrying cannot help,
            # but another response_format may (see OpenAIProvider.complete_json).
            return Failure("fatal", f"{UNSUPPORTED_FORMAT}: {_short(exc.message)}")
        retry_after = exc.response.headers.get("retry-after") if exc.response else None
        return classify_status(exc.status_code, _short(exc.message), retry_after)
    if isinstance(exc, openai.APIResponseValidationError):
        return Failure("fatal", f"the server's response is not a chat completion: {exc}")
    return None


def _short(text: str, limit: int = 300) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[:limit] + "..."


class OpenAIProvider:
    """``openai:MODEL`` and ``openai-compatible:URL#MODEL``."""

    def __init__(
        self,
        spec: ProviderSpec,
        config: AgentConfig | None = None,
        *,
        http_client: Any = None,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        try:
            import openai
        except ImportError:  # pragma: no cover - depends on the install
            raise ProviderError(
                "the openai package is not installed: pip install 'plateflow[llm]'"
            ) from None
        if spec.kind not in ("openai", "openai-compatible"):
            raise ProviderError(f"OpenAIProvider cannot serve a {spec.kind} spec")
        self.spec = spec
        self.config = config or AgentConfig()
        self._sleep = sleep
        # A compatible server's key is bound to its URL: any other URL gets the placeholder.
        key = self.config.api_key(spec.kind, spec.base_url)
        if not key:
            if spec.kind == "openai":
                raise ProviderError(
                    "OPENAI_API_KEY is not set: export it, or put it under [keys] openai in "
                    "the config file (~/.plateflow/config.toml or $PLATEFLOW_CONFIG)"
                )
            key = _PLACEHOLDER_KEY
        self._sdk_version = openai.__version__
        # OpenAI's API always takes json_schema; a compatible server is probed once.
        self._format: str | None = "json_schema" if spec.kind == "openai" else None
        self._httpx: Any = None
        if http_client is None:
            http_client, self._httpx = sdk_http_client(openai.DefaultHttpxClient)
        policy = self.config.client
        self._client = openai.OpenAI(
            api_key=key,
            base_url=spec.base_url,  # None: $OPENAI_BASE_URL or the SDK default
            timeout=policy.timeout_s,
            max_retries=0,  # retries are ours (agents.retry), so each one is counted
            http_client=http_client,
        )
        self.endpoint = endpoint_of(self._client)  # what provenance records: the real URL
        if spec.kind == "openai-compatible" and self._httpx is not None:
            # Before anything is stored: a server that is not running is a setup error.
            check_reachable(self.endpoint, policy.connect_timeout_s, str(spec))

    def _timeout(self, budget: CallBudget) -> Any:
        connect, read = budget.try_timeout()
        if self._httpx is None:  # a caller's own client (tests): a plain number
            return read
        return self._httpx.Timeout(read, connect=connect)

    def info(self) -> dict[str, Any]:
        return {
            "provider": self.spec.kind,
            "model": self.spec.model,
            "endpoint": self.endpoint,
            "sdk": "openai",
            "sdk_version": self._sdk_version,
        }

    @staticmethod
    def _response_format(style: str, name: str, schema: dict[str, Any]) -> dict[str, Any]:
        if style == "json_schema":
            # strict mode needs every property required; the protocol schema has
            # defaults, so the schema guides the server and pydantic checks the result.
            return {"type": "json_schema",
                    "json_schema": {"name": name, "schema": schema, "strict": False}}
        return {"type": "json_object", "schema": schema}

    def _params(self) -> dict[str, Any]:
        call = self.config.call
        params: dict[str, Any] = {}
        if call.temperature is not None:
            params["temperature"] = call.temperature
        if call.top_p is not None:
            params["top_p"] = call.top_p
        if call.seed is not None:
            params["seed"] = call.seed
        # OpenAI's own API wants max_completion_tokens (reasoning models reject
        # max_tokens); compatible servers such as llama.cpp only know max_tokens.
        key = "max_completion_tokens" if self.spec.kind == "openai" else "max_tokens"
        params[key] = call.max_tokens
        return params

    def complete_json(
        self,
        system: str,
        user: str,
        schema: dict[str, Any],
        *,
        name: str = "result",
        history: Sequence[Message] = (),
    ) -> Reply:
        messages: list[dict[str, str]] = [{"role": "system", "content": system}]
        messages += [{"role": m.role, "content": m.content} for m in history]
        messages.append({"role": "user", "content": user})
        params = self._params()
        started = time.perf_counter()
        styles = [self._format] if self._format else list(FORMATS)
        spent = 0  # tries used on a response_format the server turned down
        budget = CallBudget(self.config.client)
        for style in styles:
            try:
                response, tries = call_with_retries(
                    lambda style=style: self._client.chat.completions.create(
                        model=self.spec.model, messages=messages,  # type: ignore[arg-type]
                        response_format=self._response_format(style, name, schema),  # type: ignore[arg-type]
                        timeout=self._timeout(budget),
                        **params,
                    ),
                    self.config.client,
                    classify_openai_error,
                    what=str(self.spec),
                    endpoint=self.endpoint,
                    sleep=self._sleep,
                    budget=budget,
                )
            except ProviderCallFailed as exc:
                if UNSUPPORTED_FORMAT in str(exc) and style != styles[-1]:
                    spent += exc.tries
                    continue
                raise
            self._format = style
            tries += spent
            break
        params = {**params, "response_format": self._format}
        latency = time.perf_counter() - started
        return self._reply(response, latency, tries, params)

    def _reply(self, response: Any, latency: float, tries: int, params: dict) -> Reply:
        if not hasattr(response, "choices"):
            # The SDK hands back the raw body when it is not JSON (e.g. a proxy's HTML page).
            raise ProviderCallFailed(
                f"{self.spec}: the server at {self.endpoint} answered with something that "
                f"is not a chat completion: {_short(str(response), 120)!r}; check the URL",
                kind="fatal", tries=tries)
        usage = None
        if getattr(response, "usage", None) is not None:
            usage = Usage(input_tokens=response.usage.prompt_tokens or 0,
                          output_tokens=response.usage.completion_tokens or 0)
        choices = getattr(response, "choices", None) or []
        model = getattr(response, "model", "") or ""
        if not choices:
            return Reply(text="", usage=usage, latency_s=latency, model=model, tries=tries,
                         params_sent=params, parse_error="the response has no choices")
        choice = choices[0]
        message = choice.message
        text = message.content or ""
        refusal = getattr(message, "refusal", None)
        parsed, error = decode_json(text) if text.strip() else (None, "empty")
        return Reply(
            text=text, parsed=parsed, parse_error=error, usage=usage, latency_s=latency,
            finish_reason="refusal" if refusal else choice.finish_reason, refusal=refusal,
            model=model, tries=tries, params_sent=params,
        )
