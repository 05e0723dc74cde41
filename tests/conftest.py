"""Shared test fixtures and the rule for optional extras.

Each area keeps its own tests (and conftest) in its folder.

A test module (or conftest) that imports a module of an optional extra that is not
installed (numpy, hypothesis, httpx, fastapi, opentrons ...) is reported as *skipped*,
naming the extra to install, instead of a collection error; so is a test that fails
because such a module is missing at run time, or because the plateflow command it runs
stopped with plateflow's one-line "... is not installed: pip install 'plateflow[X]'".
README's test command installs the ``dev`` extra; ``.ci/run`` installs ``all`` and sets
``CI=true``, and there a missing module stays a failure (CI must not skip silently).
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
SHARED_BENCHMARK = REPO.parent / "shared" / "benchmark" / "dev"

EXTRAS = {
    "numpy": "analysis", "scipy": "analysis", "matplotlib": "analysis", "openpyxl": "analysis",
    "hypothesis": "dev", "playwright": "dev", "httpx": "dev",
    "openai": "llm", "anthropic": "llm", "httpx2": "llm",
    "fastapi": "web", "uvicorn": "web", "multipart": "web", "starlette": "web",
    "opentrons": "robots", "pylabrobot": "robots", "llama_cpp": "llamacpp",
    "psycopg": "postgres", "argon2": "lab",
}
"""Top-level module -> the pyproject extra that provides it."""

_MISSING = re.compile(r"No module named '([\w.]+)'")
_PLATEFLOW_SAYS_MISSING = re.compile(
    r"(\w+)(?: package)? is (?:not installed|missing)\)?: pip install 'plateflow\[(\w+)\]'")
"""plateflow's own one-line error for a missing extra (a CLI test whose command needs it)."""


def _skip_reason(text: str) -> str | None:
    """'needs ...' when ``text`` reports a missing module of an optional extra, else None."""
    if os.environ.get("CI") == "true":
        return None
    match = _MISSING.search(text)
    if match is None:
        return None
    module = match.group(1).split(".")[0]
    extra = EXTRAS.get(module)
    if extra is None:
        return None  # a missing module that no extra provides is a real error
    return f"needs {module}: pip install -e '.[{extra}]'"


@pytest.hookimpl(wrapper=True)
def pytest_make_collect_report(collector: pytest.Collector):
    report = yield
    if report.failed:
        reason = _skip_reason(str(report.longrepr))
        if reason is not None:
            report.outcome = "skipped"
            report.longrepr = (str(collector.path), 0, f"Skipped: {reason}")
    return report


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo):
    report = yield
    excinfo = call.excinfo
    if not report.failed or excinfo is None or os.environ.get("CI") == "true":
        return report
    reason = None
    if excinfo.errisinstance(ModuleNotFoundError):
        reason = _skip_reason(str(excinfo.value))
    else:
        said = _PLATEFLOW_SAYS_MISSING.search(str(report.longrepr))
        if said is not None and said.group(1) in EXTRAS:
            reason = f"needs {said.group(1)}: pip install -e '.[{said.group(2)}]'"
    if reason is not None:
        report.outcome = "skipped"
        report.longrepr = (str(item.path), item.location[1] or 0, f"Skipped: {reason}")
    return report


@pytest.fixture
def repo() -> Path:
    return REPO


@pytest.fixture
def shared_dev() -> Path:
    """The third-party dev cases; tests that need them skip when ../shared is absent."""
    if not SHARED_BENCHMARK.is_dir():
        pytest.skip("../shared/benchmark/dev is not present")
    return SHARED_BENCHMARK


# --- the run store on both databases ---------------------------------------------------------

def _pg_unavailable(reason: str) -> None:
    """Skip a PostgreSQL test where no server is given; on CI (``CI=true``) fail instead."""
    if os.environ.get("CI") == "true":
        pytest.fail(f"PostgreSQL store tests must run on CI: {reason}")
    pytest.skip(f"no PostgreSQL server: {reason} (start one with: "
                "export PLATEFLOW_TEST_PG_URL=$(.ci/postgres))")


@pytest.fixture
def pg_url():
    """A PostgreSQL store URL in a fresh schema of ``$PLATEFLOW_TEST_PG_URL``'s database,
    dropped after the test."""
    import uuid

    base = os.environ.get("PLATEFLOW_TEST_PG_URL", "").strip()
    if not base:
        _pg_unavailable("PLATEFLOW_TEST_PG_URL is not set")
    try:
        import psycopg
    except ModuleNotFoundError:
        _pg_unavailable("psycopg is not installed: pip install -e '.[postgres]'")
    schema = f"test_{uuid.uuid4().hex[:12]}"
    try:
        with psycopg.connect(base, autocommit=True, connect_timeout=5) as db:
            db.execute(f"CREATE SCHEMA {schema}")
    except psycopg.Error as exc:
        _pg_unavailable(f"{base} is not reachable ({str(exc).strip().splitlines()[0]})")
    joiner = "&" if "?" in base else "?"
    yield f"{base}{joiner}options=-csearch_path%3D{schema}"
    with psycopg.connect(base, autocommit=True, connect_timeout=5) as db:
        db.execute(f"DROP SCHEMA {schema} CASCADE")


@pytest.fixture(params=["sqlite", "postgresql"])
def store_url(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    """A fresh, empty run store on each database: a SQLite file, then PostgreSQL."""
    if request.param == "sqlite":
        return str(tmp_path / "runs.sqlite")
    return request.getfixturevalue("pg_url")
