"""The app factory for several server processes: ``uvicorn --workers N`` or
``plateflow serve --processes N``.

uvicorn starts each process from an import string, so the settings travel in one
environment variable, ``PLATEFLOW_SERVE_SETTINGS`` (JSON with the keyword arguments
of :func:`plateflow.web.app.create_app`, plus ``config``: the config file's path).
Without it the factory builds the app from the usual defaults (``$PLATEFLOW_STORE``,
``$PLATEFLOW_SERVE_MODELS``, the config file), so this works by hand too::

    PLATEFLOW_STORE=postgresql://plateflow@db/plateflow \\
        uvicorn --factory plateflow.web.factory:app_from_env --workers 4 --port 8000

The processes share nothing but the store: use PostgreSQL (SQLite works, its writers
queue on one file lock).  Each process admits its own ``max_jobs``/``max_queue``/
``per_client``, so the limits of the whole server are N times these.
"""

from __future__ import annotations

import json
import os
from typing import Any

from fastapi import FastAPI

from plateflow.errors import InputError

ENV = "PLATEFLOW_SERVE_SETTINGS"
KEYS = ("store_path", "platform", "allowed_hosts", "models", "max_jobs", "max_queue",
        "per_client", "accounts", "cookie_secure")


def settings_env(config: str | None = None, **settings: Any) -> str:
    """The JSON ``plateflow serve`` puts in ``$PLATEFLOW_SERVE_SETTINGS``."""
    unknown = set(settings) - set(KEYS)
    if unknown:
        raise ValueError(f"not create_app settings: {sorted(unknown)}")
    data = {k: (str(v) if k == "store_path" and v is not None else v)
            for k, v in settings.items()}
    return json.dumps({**data, "config": config})


def app_from_env() -> FastAPI:
    """Build the web app from ``$PLATEFLOW_SERVE_SETTINGS`` (see the module docstring)."""
    from plateflow.agents.config import load_config
    from plateflow.web.app import create_app

    raw = os.environ.get(ENV, "").strip()
    try:
        data = json.loads(raw) if raw else {}
    except json.JSONDecodeError as exc:
        raise InputError(f"${ENV} is not JSON: {exc}") from None
    if not isinstance(data, dict):
        raise InputError(f"${ENV} must be a JSON object of create_app settings")
    config = data.pop("config", None)
    unknown = set(data) - set(KEYS)
    if unknown:
        raise InputError(f"${ENV}: unknown settings {sorted(unknown)} (known: {list(KEYS)})")
    return create_app(**data, config=load_config(config))
