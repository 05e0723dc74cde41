"""Fields added after files were first stored: dumped only when they differ from their
default, so stored plans and protocols (and the digests of their JSON) stay the same."""

from __future__ import annotations

from typing import Any


def drop_new_defaults(data: Any, defaults: dict[str, Any]) -> Any:
    """``data`` (a model's dump) without the keys of ``defaults`` that hold their default."""
    if isinstance(data, dict):
        for key, default in defaults.items():
            if key in data and data[key] == default:
                del data[key]
    return data
