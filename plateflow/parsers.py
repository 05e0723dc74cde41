"""Every parser spec in one place: ``rules`` and the model-based ones.

:func:`plateflow.parse.get_parser` knows the parsers registered in
:mod:`plateflow.parse.registry` (``rules`` and whatever registered itself).  The
model-based specs (``openai:...``, ``anthropic:...``, ``llamacpp:...``) live in
:mod:`plateflow.agents`, which imports the parser; so the parser package must not
import the agents (that was an import circle).  This module sits above both and
loads the agents only when a spec the parser does not know is asked for, so the
offline path never imports them.
"""

from __future__ import annotations

from plateflow.parse.registry import Parser, known_parser, parser_names
from plateflow.parse.registry import get_parser as _registered

__all__ = ["get_parser", "parser_names"]


def get_parser(spec: str = "rules") -> Parser:
    """The parser ``spec`` names, model-based ones included; InputError names the known specs."""
    name = (spec or "rules").split(":", 1)[0].strip().lower()
    if not known_parser(name):
        _load_model_parsers()
    return _registered(spec)


def _load_model_parsers() -> None:
    """Register the model-based specs on first use.

    The import needs no LLM SDK (providers import theirs when a call is made); a
    broken optional install only leaves those specs unknown.
    """
    try:
        from plateflow.agents.registration import register_llm_parsers
    except ImportError:
        return
    register_llm_parsers()
