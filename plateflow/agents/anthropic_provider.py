"""Anthropic models via the official SDK, with a forced tool call for JSON output.

The schema is offered as the input schema of a single tool and ``tool_choice`` forces
the model to call it, so the reply arrives as a JSON object (the tool input) rather
than prose.  This SDK's Messages API takes no temperature, top-p or seed; the
configured values are therefore recorded as not sent, so provenance stays honest.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from typing import Any

from plateflow.agents.base import Message, Reply, Usage, decode_json
from plateflow.agents.config import AgentConfig
from plateflow.agents.retry import CallBudget, Failure, call_with_retries, classify_status
from plateflow.agents.spec import ProviderSpec
from plateflow.agents.transport import endpoint_of, sdk_http_client
from plateflow.errors import ProviderError


def classify_anthropic_error(exc: BaseException) -> Failure | None:
    """Map an ``anthropic`` SDK exception to a retry decision."""
    import anthropic

    if isinstance(exc, anthropic.APITimeoutError):
        return Failure("timeout", str(exc) or "request timed out")
    if isinstance(exc, anthropic.APIConnectionError):
        cause = exc.__cause__ or exc.__context__
        return Failure("connection", f"{exc} ({cause})" if cause else str(exc))
    if isinstance(exc, anthropic.APIStatusError):
        retry_after = exc.response.headers.get("retry-after") if exc.response else None
        return classify_status(exc.status_code, " ".join(str(exc.message).split())[:300],
                               retry_after)
    if isinstance(exc, anthropic.APIResponseValidationError):
        return Failure("fatal", f"the server's response is not a message: {exc}")
    return None


class AnthropicProvider:
    """``anthropic:MODEL``."""

    def __init__(
        self,
        spec: ProviderSpec,
        config: AgentConfig | None = None,
        *,
        http_client: Any = None,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        try:
            import anthropic
        except ImportError:  # pragma: no cover - depends on the install
            raise ProviderError(
                "the anthropic package is not installed: pip install 'plateflow[llm]'"
            ) from None
        if spec.kind != "anthropic":
            raise ProviderError(f"AnthropicProvider cannot serve a {spec.kind} spec")
        self.spec = spec
        self.config = config or AgentConfig()
        self._sleep = sleep
        key = self.config.api_key("anthropic")
        if not key:
            raise ProviderError(
                "ANTHROPIC_API_KEY is not set: export it, or put it under [keys] anthropic in "
                "the config file (~/.plateflow/config.toml or $PLATEFLOW_CONFIG)"
            )
        self._sdk_version = anthropic.__version__
        self._httpx: Any = None
        if http_client is None:
            http_client, self._httpx = sdk_http_client(anthropic.DefaultHttpxClient)
        self._client = anthropic.Anthropic(
            api_key=key,
            base_url=spec.base_url,  # None: $ANTHROPIC_BASE_URL or the SDK default
            timeout=self.config.client.timeout_s,
            max_retries=0,  # retries are ours (agents.retry), so each one is counted
            http_client=http_client,
        )
        self.endpoint = endpoint_of(self._client)  # what provenance records: the real URL

    def _timeout(self, budget: CallBudget) -> Any:
        connect, read = budget.try_timeout()
        if self._httpx is None:  # a caller's own client (tests): a plain number
            return read
        return self._httpx.Timeout(read, connect=connect)

    def info(self) -> dict[str, Any]:
        return {
            "provider": "anthropic",
            "model": self.spec.model,
            "endpoint": self.endpoint,
            "sdk": "anthropic",
            "sdk_version": self._sdk_version,
        }

    def complete_json(
        self,
        system: str,
        user: str,
        schema: dict[str, Any],
        *,
        name: str = "result",
        history: Sequence[Message] = (),
    ) -> Reply:
        messages = [{"role": m.role, "content": m.content} for m in history]
        messages.append({"role": "user", "content": user})
        tool = {
            "name": name,
            "description": "Return the result. Call this tool exactly once with the full result.",
            "input_schema": schema,
        }
        call = self.config.call
        params: dict[str, Any] = {"max_tokens": call.max_tokens}
        unsent = [k for k in ("temperature", "top_p", "seed") if getattr(call, k) is not None]
        started = time.perf_counter()
        budget = CallBudget(self.config.client)
        response, tries = call_with_retries(
            lambda: self._client.messages.create(
                model=self.spec.model,
                system=system,
                messages=messages,  # type: ignore[arg-type]
                tools=[tool],  # type: ignore[list-item]
                tool_choice={"type": "tool", "name": name},
                max_tokens=call.max_tokens,
                timeout=self._timeout(budget),
            ),
            self.config.client,
            classify_anthropic_error,
            what=str(self.spec),
            endpoint=self.endpoint,
            sleep=self._sleep,
            budget=budget,
        )
        latency = time.perf_counter() - started
        sent = {**params, "not_sent": unsent} if unsent else params
        return self._reply(response, name, latency, tries, sent)

    @staticmethod
    def _reply(response: Any, name: str, latency: float, tries: int, params: dict) -> Reply:
        usage = None
        if getattr(response, "usage", None) is not None:
            usage = Usage(input_tokens=response.usage.input_tokens or 0,
                          output_tokens=response.usage.output_tokens or 0)
        stop = getattr(response, "stop_reason", None)
        finish = {"max_tokens": "length", "refusal": "refusal", "end_turn": "stop",
                  "tool_use": "stop"}.get(stop or "", stop)
        blocks = list(getattr(response, "content", None) or [])
        tool_input = next((b.input for b in blocks
                           if getattr(b, "type", "") == "tool_use" and b.name == name), None)
        prose = "".join(getattr(b, "text", "") for b in blocks if getattr(b, "type", "") == "text")
        model = getattr(response, "model", "") or ""
        refusal = (prose.strip() or "refused") if stop == "refusal" else None
        if tool_input is not None and stop != "max_tokens":
            return Reply(text=json.dumps(tool_input), parsed=tool_input, usage=usage,
                         latency_s=latency, finish_reason=finish, refusal=refusal, model=model,
                         tries=tries, params_sent=params)
        # No (complete) tool call: the model answered in prose or was cut off.
        parsed, error = decode_json(prose) if prose.strip() else (None, "no tool call")
        if stop == "max_tokens":
            parsed, error = None, "cut off at max_tokens before the tool call was complete"
        return Reply(text=prose, parsed=parsed, parse_error=error, usage=usage,
                     latency_s=latency, finish_reason=finish, refusal=refusal, model=model,
                     tries=tries, params_sent=params)
