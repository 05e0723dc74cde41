"""The server's allow-list of model specs: the only parsers and validators a request may name.

A spec names where calls go and which key travels with them
(``openai-compatible:http://any.host/v1#m`` would send the server's key anywhere;
``llamacpp:/path`` reaches the model loader with a path), so a web request never
chooses one freely.  The operator lists the specs, first source that gives any wins:

1. ``plateflow serve --model SPEC`` (repeatable);
2. ``$PLATEFLOW_SERVE_MODELS`` (comma-separated);
3. ``[server] models = [...]`` in the config file.

Without any, the page offers the offline rules plus the suggested OpenAI and
Anthropic models whose key this server has (their endpoints are the providers' own,
or the operator's ``*_BASE_URL``).  ``rules`` is always allowed.  The page shows
exactly this list, and ``POST /api/translate`` refuses anything else with HTTP 400.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

from plateflow.agents.config import AgentConfig
from plateflow.agents.spec import parse_spec
from plateflow.errors import InputError

ENV = "PLATEFLOW_SERVE_MODELS"

SUGGESTED = (("openai", "openai:gpt-4.1"), ("anthropic", "anthropic:claude-sonnet-4-6"))
"""Offered without an allow-list when the server has the provider's key."""


def canonical(spec: str) -> str:
    """One spelling per spec, so ``openai:gpt-4.1 `` and ``openai:gpt-4.1`` compare equal."""
    return str(parse_spec(spec))


def allowed_models(explicit: Sequence[str] | None = None,
                   config: AgentConfig | None = None) -> tuple[str, ...]:
    """The allow-list, ``rules`` first; a malformed spec is an error at start-up."""
    config = config or AgentConfig()
    env = [s for s in os.environ.get(ENV, "").split(",") if s.strip()]
    given = list(explicit or []) or env or list(config.server.models)
    if not given:
        given = [spec for kind, spec in SUGGESTED if config.has_key(kind)]
    specs = ["rules"]
    for raw in given:
        try:
            spec = canonical(raw)
        except InputError as exc:
            raise InputError(f"model allow-list: {exc}") from None
        if spec not in specs:
            specs.append(spec)
    return tuple(specs)


def check_allowed(spec: str, allowed: Sequence[str], role: str) -> str:
    """The canonical spec, or :class:`NotAllowed` naming the specs this server offers."""
    name = canonical(spec)  # a malformed spec says what a valid one looks like
    if name not in allowed:
        raise NotAllowed(f"{role} '{spec}' is not offered by this server (it offers: "
                         f"{', '.join(allowed)}); the operator adds models with "
                         "'plateflow serve --model SPEC' or [server] models in the config file")
    return name


class NotAllowed(InputError):
    """A well-formed spec that is not on the allow-list (HTTP 400)."""


def describe(allowed: Sequence[str], config: AgentConfig | None = None) -> list[dict]:
    """The page's choices: every allowed spec, with whether it can run here."""
    config = config or AgentConfig()
    options = []
    for name in allowed:
        spec = parse_spec(name)
        if spec.kind == "rules":
            options.append({"id": "rules", "label": "rules (offline)", "available": True})
            continue
        needs_key = spec.kind in ("openai", "anthropic")
        available = config.has_key(spec.kind) if needs_key else True
        options.append({"id": name, "label": name, "available": available})
    return options
