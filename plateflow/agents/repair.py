"""The schema-repair conversation every model agent uses.

A model's reply is read into a typed object; a reply that cannot be used (empty,
refused, truncated, not JSON, off-schema) goes back to the model with the reason, up
to ``repairs`` more times, as pydantic-ai and instructor do.  Every call is recorded.
The parser agent and the direct mapper differ only in what they read the reply into.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Generic, TypeVar

from plateflow.agents.base import CallRecord, Message, Provider, Reply
from plateflow.agents.config import AgentConfig
from plateflow.errors import ProviderError
from plateflow.model.platform import Platform

T = TypeVar("T")

Reader = Callable[[Reply], "tuple[T | None, str | None]"]
"""Turns a reply into (value, None) or (None, why it cannot be used)."""


@dataclass
class RepairResult(Generic[T]):
    """The value read from the first usable reply, or why there is none."""

    value: T | None = None
    error: str | None = None
    fatal: bool = False
    schema_failures: int = 0
    calls: list[CallRecord] = field(default_factory=list)


def ask_with_repairs(
    provider: Provider,
    *,
    system: str,
    message: str,
    schema: dict[str, Any],
    name: str,
    read: Callable[[Reply], tuple[T | None, str | None]],
    repairs: int,
    purpose: str,
    again: str,
) -> RepairResult[T]:
    """Ask ``provider`` until ``read`` accepts a reply, at most ``repairs + 1`` calls.

    ``again`` is appended to the reason in a repair turn (what to answer instead). A
    transport failure (ProviderError) ends the conversation as fatal: the loop stops the
    run rather than spending attempts on a dead endpoint.
    """
    result: RepairResult[T] = RepairResult()
    spec = str(provider.spec)
    history: list[Message] = []
    for _ in range(repairs + 1):
        try:
            reply = provider.complete_json(system, message, schema, name=name, history=history)
        except ProviderError as exc:
            result.calls.append(CallRecord(purpose=purpose, spec=spec, system=system,
                                           user=message, error=str(exc),
                                           error_kind=getattr(exc, "kind", ""),
                                           tries=getattr(exc, "tries", 1)))
            result.error, result.fatal = str(exc), True
            return result
        value, problem = read(reply)
        result.calls.append(CallRecord.of(purpose, spec, system, message, reply, problem))
        if value is not None:
            result.value = value
            return result
        result.schema_failures += 1
        result.error = problem
        history += [Message(role="user", content=message),
                    Message(role="assistant", content=reply.text or "(empty reply)")]
        message, purpose = f"Your reply could not be used: {problem}. {again}", "repair"
    return result


class ModelAgent:
    """What every model-backed agent holds: its provider, target platform and config."""

    def __init__(self, provider: Provider, platform: Platform,
                 config: AgentConfig | None = None) -> None:
        self.provider = provider
        self.platform = platform
        self.config = config or AgentConfig()
        self.name = str(provider.spec)

    def info(self) -> dict[str, Any]:
        return self.provider.info()
