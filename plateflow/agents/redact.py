"""Redaction of secrets in provider error text, applied once at the provider boundary.

A model server may echo what it received (a proxy's error page quoting the
``Authorization`` header, a debug body listing the request), and that text then
travels into the run store, ``validation.json``, ``NOT_VERIFIED.txt``, the console,
the web job and the report.  :func:`redact` is the one function that cleans it:
every :class:`~plateflow.agents.retry.ProviderCallFailed` passes its message through
it when it is created, so nothing downstream ever holds the raw text.

Two kinds of secret are removed:

* the keys this process actually uses (every key :meth:`AgentConfig.api_key` hands
  out is remembered here, and the key variables of the environment are read on each
  call), wherever they appear, even without a recognisable prefix;
* anything shaped like a credential: ``sk-...`` tokens, ``Bearer ...`` values,
  ``api_key=...`` / ``x-api-key: ...`` / ``"authorization": "..."`` pairs.

The patterns have no nested or overlapping quantifiers, so they run in linear time
on any error body.
"""

from __future__ import annotations

import os
import re
import threading
from collections.abc import Iterable

from plateflow.regex_cache import compile as re_compile  # kept on disk

MASK = "[redacted]"

KEY_ENVIRONMENT = ("OPENAI_API_KEY", "ANTHROPIC_API_KEY", "OPENAI_COMPATIBLE_API_KEY")
"""Environment variables holding keys: their values are redacted even if never used."""

MIN_SECRET_CHARS = 6
"""Shorter values are not treated as secrets (masking every "abc" would garble text)."""

_PATTERNS: tuple[tuple[re.Pattern[str], str], ...] = (
    # "Authorization: Bearer X", "bearer=X": the scheme word stays, the token goes.
    (re_compile(r"(?i)\b(bearer|basic|token)(\s+|=)[A-Za-z0-9._~+/=\-]{6,}"), rf"\1\2{MASK}"),
    # Name/value pairs: api_key=X, "x-api-key": "X", authorization: X, secret: X ...
    (re_compile(r"(?i)\b(api[_-]?key|x-api-key|access[_-]?token|auth[_-]?token|"
                r"authorization|secret|password)(\"?'?\s{0,3}[:=]\s{0,3}\"?'?)"
                r"(?!bearer\b|basic\b|token\b)[^\s\"',;&}]{6,}"), rf"\1\2{MASK}"),
    # Provider key shapes: OpenAI / Anthropic (sk-..., sk-ant-...), Google (AIza...).
    (re_compile(r"\bsk-[A-Za-z0-9_\-]{6,}"), MASK),
    (re_compile(r"\bAIza[0-9A-Za-z_\-]{20,}"), MASK),
)

_known: set[str] = set()
_lock = threading.Lock()


def remember_secret(value: str | None) -> None:
    """Add a key in use to the values :func:`redact` removes (ignored when too short)."""
    if value and len(value.strip()) >= MIN_SECRET_CHARS:
        with _lock:
            _known.add(value.strip())


def _secrets(extra: Iterable[str]) -> list[str]:
    values = {v.strip() for v in extra if v and len(v.strip()) >= MIN_SECRET_CHARS}
    for name in KEY_ENVIRONMENT:
        value = os.environ.get(name, "").strip()
        if len(value) >= MIN_SECRET_CHARS:
            values.add(value)
    with _lock:
        values |= _known
    # Longest first, so a key that contains another is removed whole.
    return sorted(values, key=len, reverse=True)


def redact(text: str, extra: Iterable[str] = ()) -> str:
    """``text`` with every known key and every credential-shaped token masked."""
    if not text:
        return text
    for secret in _secrets(extra):
        if secret in text:
            text = text.replace(secret, MASK)
    for pattern, replacement in _PATTERNS:
        text = pattern.sub(replacement, text)
    return text
