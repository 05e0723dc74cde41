"""Fields added after files were first stored: dumped only when they differ from their
default, so stored plans and protocols (and the digests of their JSON) stay the same."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


def at_default(default: Any) -> Callable[[Any], bool]:
    """A ``Field(exclude_if=...)`` test: the field is left out of a dump at ``default``.

    Applied by pydantic-core field by field as it serializes; a wrapping
    ``model_serializer`` (the earlier way) made every dump build the model's whole Python
    dict first and serialize that again (a 1536-well plan: ~0.15 s per dump).
    """
    return lambda value: value == default
