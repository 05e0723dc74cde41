"""The one small interface every model provider implements, and what a call returns.

A provider turns (system prompt, user message, JSON schema) into a :class:`Reply`.
Transport trouble (timeouts, connection errors, 429, 5xx) is retried inside the
provider (:mod:`plateflow.agents.retry`) and, when the retries are spent, raised as
:class:`plateflow.errors.ProviderError`.  Everything the *model* does wrong (an empty
reply, a refusal, truncated or malformed JSON) comes back as a normal Reply whose
:meth:`Reply.problem` says what is wrong, so that the caller can feed it back to the
model and count it.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from typing import Any, Literal, Protocol, runtime_checkable

from pydantic import BaseModel, ConfigDict, Field

from plateflow.agents.spec import ProviderSpec
from plateflow.model.empty import empty_dict
from plateflow.regex_cache import compile as re_compile  # kept on disk


class Usage(BaseModel):
    """Token counts as the provider reported them."""

    model_config = ConfigDict(extra="forbid")

    input_tokens: int = 0
    output_tokens: int = 0

    def __add__(self, other: Usage) -> Usage:
        return Usage(input_tokens=self.input_tokens + other.input_tokens,
                     output_tokens=self.output_tokens + other.output_tokens)


class Message(BaseModel):
    """One earlier turn of a conversation (used to send a bad reply back for repair)."""

    # defer_build: an offline translate never validates this model; it is built on first
    # use, not at import (issue 15)
    model_config = ConfigDict(extra="forbid", defer_build=True)

    role: Literal["user", "assistant"]
    content: str


class Reply(BaseModel):
    """A model's answer to one call, with what provenance needs."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    text: str = ""
    parsed: Any = Field(default=None, description="The reply's JSON value, if it decoded.")
    parse_error: str | None = Field(default=None, description="Why the text is not JSON.")
    usage: Usage | None = None
    latency_s: float = 0.0
    finish_reason: str | None = Field(
        default=None, description='Normalized: "stop", "length", "refusal", "content_filter".'
    )
    refusal: str | None = None
    model: str = Field(default="", description="The model (snapshot) that answered.")
    tries: int = Field(default=1, description="HTTP attempts made, retries included.")
    params_sent: dict[str, Any] = Field(default_factory=empty_dict)

    def problem(self) -> str | None:
        """What makes this reply unusable as JSON, in words fit for the model, or None."""
        if self.refusal or self.finish_reason in ("refusal", "content_filter"):
            return f"the model refused to answer ({self.refusal or self.finish_reason})"
        if self.parsed is None:
            why = self.parse_error or "not JSON"
            if self.finish_reason == "length":
                return f"the reply was cut off at the token limit and is incomplete JSON ({why})"
            if not self.text.strip():
                return "the reply was empty"
            return f"the reply is not valid JSON ({why})"
        if self.finish_reason == "length":
            return "the reply was cut off at the token limit"
        return None


@runtime_checkable
class Provider(Protocol):
    """A model that answers with JSON matching a schema."""

    spec: ProviderSpec

    def complete_json(
        self,
        system: str,
        user: str,
        schema: dict[str, Any],
        *,
        name: str = "result",
        history: Sequence[Message] = (),
    ) -> Reply:
        """One call: ``history`` turns come before ``user``; raises ProviderError on
        transport failure after the configured retries."""
        ...

    def info(self) -> dict[str, Any]:
        """Provenance: provider, model, endpoint, sdk and sdk_version."""
        ...


_FENCE = re_compile(r"^\s*```(?:json|JSON)?\s*\n?(.*?)\n?```\s*$", re.DOTALL)


def decode_json(text: str) -> tuple[Any, str | None]:
    """Decode a reply's JSON, tolerating a Markdown code fence around it.

    Returns ``(value, None)`` or ``(None, reason)``; nothing else is guessed (no
    repair of broken JSON: a broken reply goes back to the model).
    """
    body = text.strip()
    fenced = _FENCE.match(body)
    if fenced:
        body = fenced.group(1).strip()
    if not body:
        return None, "empty"
    try:
        return json.loads(body), None
    except json.JSONDecodeError as exc:
        at_end = exc.pos >= len(body) - 1
        hint = " (it ends before the JSON is complete)" if at_end else ""
        return None, f"{exc.msg} at line {exc.lineno} column {exc.colno}{hint}"


class CallRecord(BaseModel):
    """One model call as the run record keeps it: the prompt, the reply, what went wrong."""

    model_config = ConfigDict(extra="forbid", defer_build=True)

    purpose: str = Field(description='"parse", "repair", "validate" or "direct".')
    spec: str
    system: str = ""
    user: str = ""
    reply: str = ""
    problem: str | None = Field(default=None, description="Why the reply was not usable.")
    error: str | None = Field(default=None, description="Transport failure, if the call failed.")
    error_kind: str = Field(
        default="", description='Its kind: "connection", "timeout", "rate_limit", "server" or '
        '"fatal" (a refused key, an unknown model or URL); "" for none or unknown.')
    latency_s: float = 0.0
    usage: Usage | None = None
    tries: int = 1
    model: str = ""
    params_sent: dict[str, Any] = Field(default_factory=empty_dict)

    @classmethod
    def of(cls, purpose: str, spec: str, system: str, user: str, reply: Reply,
           problem: str | None) -> CallRecord:
        return cls(purpose=purpose, spec=spec, system=system, user=user, reply=reply.text,
                   problem=problem, latency_s=reply.latency_s, usage=reply.usage,
                   tries=reply.tries, model=reply.model, params_sent=reply.params_sent)
