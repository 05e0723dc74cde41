"""Parser specs: ``rules`` (this package) and whatever other parsers register themselves.

``plateflow score --parser SPEC`` and the translation loop get a parser through
:func:`plateflow.parsers.get_parser`, which also loads the model-based specs of
:mod:`plateflow.agents`; this module never imports the agents (they import the parser).
A spec is ``NAME`` or ``NAME:ARGUMENT`` (e.g. ``openai:gpt-4o``);
the part before the colon picks a factory registered with :func:`register_parser`,
which receives the whole spec and returns a ``Callable[[str], StructuredProtocol]``.
"""

from __future__ import annotations

from collections.abc import Callable

from plateflow.errors import InputError
from plateflow.model.protocol import StructuredProtocol

Parser = Callable[[str], StructuredProtocol]
ParserFactory = Callable[[str], Parser]

_FACTORIES: dict[str, ParserFactory] = {}


def register_parser(name: str, factory: ParserFactory) -> None:
    """Make ``name`` (and ``name:...``) a parser spec; ``factory(spec)`` builds the parser."""
    _FACTORIES[name.lower()] = factory


def parser_names() -> list[str]:
    """The registered spec names, ``rules`` first."""
    return sorted(_FACTORIES, key=lambda n: (n != "rules", n))


def known_parser(name: str) -> bool:
    """Whether a spec name (the part before the colon) is registered."""
    return name.strip().lower() in _FACTORIES


def get_parser(spec: str = "rules") -> Parser:
    """The parser a spec names; raises InputError naming the known specs otherwise."""
    name = (spec or "rules").split(":", 1)[0].strip().lower()
    factory = _FACTORIES.get(name)
    if factory is None:
        known = ", ".join(parser_names())
        raise InputError(f"unknown parser '{spec}' (known: {known})")
    return factory(spec)


def _rules(spec: str) -> Parser:
    if ":" in spec:
        raise InputError(f"parser 'rules' takes no argument (got '{spec}')")
    from plateflow.parse.parser import parse_protocol

    return parse_protocol


register_parser("rules", _rules)
