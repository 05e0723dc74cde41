"""Fixtures of the loop tests."""

from __future__ import annotations

import re

import pytest

from plateflow import regex_cache
from tests.loop.cache_state import forget


@pytest.fixture
def cache_home(tmp_path, monkeypatch):
    """A home of the test's own, both caches on and nothing known yet; ``re`` compiles as
    it does of itself (a CLI command run in this process earlier put the pattern cache in
    front of it, which would count the test's own patterns as learned)."""
    monkeypatch.setenv("PLATEFLOW_HOME", str(tmp_path))
    monkeypatch.delenv("PLATEFLOW_YAML_CACHE", raising=False)
    if hasattr(regex_cache, "_plain"):
        monkeypatch.setattr(re._compiler, "compile", regex_cache._plain)
    forget()
    yield tmp_path
    forget()
