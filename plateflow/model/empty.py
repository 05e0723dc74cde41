"""Default factories of pydantic fields that start empty: ``Field(default_factory=empty_list)``.

pydantic asks every field's default factory for its signature when it builds a model class
(does the factory take the validated data?).  A builtin's signature (``list``, ``dict``,
``set``) is parsed from its text signature with :mod:`tokenize`, ~0.3 ms each; plateflow's
~60 such fields cost a CLI start ~30 ms that plain Python functions do not (issue 15).
Each call gives a new empty container, as the builtin would.
"""

from __future__ import annotations

from typing import Any

__all__ = ["empty_dict", "empty_list", "empty_set"]


def empty_list() -> list[Any]:
    """A new empty list."""
    return []


def empty_dict() -> dict[Any, Any]:
    """A new empty dict."""
    return {}


def empty_set() -> set[Any]:
    """A new empty set."""
    return set()
