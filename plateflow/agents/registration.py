"""Model specs as parser specs of :func:`plateflow.parsers.get_parser`.

``get_parser("openai:gpt-4.1")`` (used by scoring and the evaluation) returns a plain
``text -> StructuredProtocol`` callable: one Parser Agent call with schema repairs,
no validation loop (that is :func:`plateflow.loop.translate`).
:func:`plateflow.parsers.get_parser` calls :func:`register_llm_parsers` the first time a
spec the rule-based registry does not know is asked for; importing this module (or
:mod:`plateflow.agents`) registers nothing and does not load the parser.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from plateflow.agents.spec import parse_spec
from plateflow.errors import ProviderError

if TYPE_CHECKING:
    from plateflow.model.protocol import StructuredProtocol

LLM_KINDS = ("openai", "anthropic", "openai-compatible", "llamacpp")


def llm_parser(spec: str) -> Callable[[str], StructuredProtocol]:
    """A one-shot LLM parser for ``spec`` (config from $PLATEFLOW_CONFIG or the default)."""
    from plateflow.agents.config import load_config
    from plateflow.agents.factory import build_parser
    from plateflow.model.layout import default_layout
    from plateflow.model.platform import load_platform

    parsed = parse_spec(spec)
    platform = load_platform("bioforge")
    agent = build_parser(parsed, platform, load_config())

    def parse(text: str) -> StructuredProtocol:
        outcome = agent.parse(text, default_layout())
        if outcome.protocol is None:
            raise ProviderError(f"{parsed}: {outcome.error}")
        return outcome.protocol

    return parse


def register_llm_parsers() -> None:
    """Make each of :data:`LLM_KINDS` a parser spec (idempotent: a re-run re-registers)."""
    from plateflow.parse.registry import register_parser

    for kind in LLM_KINDS:
        register_parser(kind, llm_parser)
