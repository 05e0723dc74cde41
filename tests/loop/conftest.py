"""Fixtures of the loop tests."""

from __future__ import annotations

import pytest

from tests.loop.cache_state import forget


@pytest.fixture
def cache_home(tmp_path, monkeypatch):
    """A home of the test's own, both caches on and nothing known yet."""
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path))
    monkeypatch.delenv("PLATEFLOW_YAML_CACHE", raising=False)
    forget()
    yield tmp_path
    forget()
