"""Fixtures of the web tests: an in-process TestClient, a live `plateflow serve`, a browser.

The browser is Debian's chromium driven by Playwright (never a downloaded build).
Browser tests skip when chromium is missing, except on CI (``CI=true``) where a
missing browser is a failure.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

try:
    import httpx
except ModuleNotFoundError:  # the 'dev' extra; every test here is skipped without it
    httpx = None  # type: ignore[assignment]

HERE = Path(__file__).resolve().parent
MISSING = [m for m in ("fastapi", "httpx") if importlib.util.find_spec(m) is None]


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    # The web app is the 'web' extra: without fastapi none of these tests can say anything.
    if not MISSING or os.environ.get("CI") == "true":
        return  # in CI a missing extra fails loudly instead
    skip = pytest.mark.skip(reason=f"{', '.join(MISSING)} not installed: "
                            "pip install -e '.[web,dev]'")
    for item in items:
        if HERE in item.path.parents:
            item.add_marker(skip)


REPO = Path(__file__).resolve().parents[2]
# --import-mode=importlib keeps test folders off sys.path; the job worker processes must
# import this folder's helper module (web_workers), so it goes on the path (the fork
# server the workers come from inherits it).
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))
CHROMIUM = os.environ.get("PLATEFLOW_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]


@pytest.fixture
def home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A private PLATEFLOW_HOME so no test touches ~/.plateflow."""
    path = tmp_path / "home"
    path.mkdir()
    monkeypatch.setenv("PLATEFLOW_HOME", str(path))
    for key in ("OPENAI_API_KEY", "ANTHROPIC_API_KEY", "PLATEFLOW_CONFIG"):
        monkeypatch.delenv(key, raising=False)
    return path


@pytest.fixture
def store_path(home: Path, request: pytest.FixtureRequest) -> Path | str:
    """The app's run store: a SQLite file; with ``PLATEFLOW_TEST_WEB_STORE=postgresql`` a
    fresh PostgreSQL schema instead (``.ci/run`` runs the store-using web tests both ways)."""
    if os.environ.get("PLATEFLOW_TEST_WEB_STORE") == "postgresql":
        return request.getfixturevalue("pg_url")
    return home / "runs.sqlite"


@pytest.fixture
def client(store_path: Path):
    from fastapi.testclient import TestClient

    from plateflow.web.app import create_app

    with TestClient(create_app(store_path=store_path)) as test_client:
        yield test_client


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


CLI = [sys.executable, "-c", "from plateflow.cli.main import app; app()"]
"""The plateflow command line, run from this checkout by the interpreter of the tests."""


# A 384-well ELISA: with two replicates a plate holds up to 192 liquids, more than the
# reference robot's 15 troughs and 96-well source plate (a 96-well plate's liquids fit).
ELISA_384 = """384-well sandwich ELISA (written for plateflow's tests)

1. Add 25 µL of each standard and sample to the wells.
2. Incubate for 1 hour at room temperature.
3. Wash the wells 3 times with 80 µL of Wash Buffer.
4. Add 25 µL of Detection Antibody to each well and incubate for 30 minutes.
5. Wash 3 times with 80 µL of Wash Buffer.
6. Add 25 µL of TMB Substrate to each well. Incubate for 15 minutes in the dark.
7. Add 25 µL of Stop Solution to each well.
8. Read the absorbance at 450 nm.
"""


def run_to_review(page, text: str) -> str:
    """Translate ``text`` and wait until the review opens by itself; returns the run id."""
    page.click("#tab-protocol")
    page.fill("#protocol-text", text)
    before = page.text_content("#review-title")
    page.click("#translate")
    page.wait_for_function(
        f"document.querySelector('#review-title').textContent !== {before!r}", timeout=60_000)
    page.wait_for_selector("#view-review.active #verdict [data-outcome]")
    return page.evaluate("location.hash").split("/")[-1]


def axe_violations(page) -> list[str] | None:
    """axe-core's violations on ``page`` (one line each), or None when axe-core is not
    installed (``npm install axe-core`` or ``$PLATEFLOW_AXE``; test_browser_axe says why)."""
    script = os.environ.get("PLATEFLOW_AXE") or REPO / "node_modules" / "axe-core" / "axe.min.js"
    if not Path(script).is_file():
        return None
    if not page.evaluate("typeof window.axe !== 'undefined'"):
        page.add_script_tag(path=str(script))
    result = page.evaluate("axe.run(document, {resultTypes: ['violations']})")
    return [f"{v['id']}: {v['help']} -> {[n['target'] for n in v['nodes'][:3]]}"
            for v in result["violations"]]


@contextmanager
def serving(args: list[str], *, env: dict, home: Path, port: int, probe: str) -> Iterator[str]:
    """A `plateflow ARGS` server subprocess, its URL once ``probe`` answers 200 (30 s at most;
    its log goes to HOME/serve.log and into the failure), stopped on exit."""
    log = (home / "serve.log").open("w")
    process = subprocess.Popen([*CLI, *args], cwd=REPO, env=env, stdout=log,
                               stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 30
    while True:
        try:
            if httpx.get(url + probe, timeout=1).status_code == 200:
                break
        except httpx.HTTPError:
            pass
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            log.close()
            pytest.fail("plateflow serve did not start:\n" + (home / "serve.log").read_text())
        time.sleep(0.2)
    try:
        yield url
    finally:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
        log.close()


@pytest.fixture(scope="module")
def live_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """A real `plateflow serve` subprocess on a free port with a temporary store."""
    home = tmp_path_factory.mktemp("serve-home")
    port = _free_port()
    env = {**os.environ, "PLATEFLOW_HOME": str(home)}
    for key in ("OPENAI_API_KEY", "ANTHROPIC_API_KEY", "PLATEFLOW_CONFIG"):
        env.pop(key, None)
    with serving(["serve", "--port", str(port), "--store", str(home / "runs.sqlite")],
                 env=env, home=home, port=port, probe="/api/options") as url:
        yield url


@pytest.fixture(scope="module")
def browser():
    """Headless Debian chromium; skipped when absent unless CI=true."""
    if not (Path(CHROMIUM).exists() or shutil.which(CHROMIUM)):
        if os.environ.get("CI") == "true":
            pytest.fail(f"chromium not found at {CHROMIUM}: .ci/run must apt-get install chromium")
        pytest.skip(f"chromium not found at {CHROMIUM}")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        if os.environ.get("CI") == "true":
            pytest.fail("playwright is not installed (pip install 'plateflow[dev]')")
        pytest.skip("playwright is not installed")
    with sync_playwright() as playwright:
        instance = playwright.chromium.launch(executable_path=CHROMIUM, headless=True,
                                              args=CHROMIUM_ARGS)
        yield instance
        instance.close()


@pytest.fixture
def page(browser, live_server: str):
    """A fresh 1280x800 page on the live server; fails the test on any page error.

    The page's Content-Security-Policy is bypassed: Playwright's waits evaluate
    script, and the escaping tests must hold without the CSP's second line of defence.
    """
    context = browser.new_context(viewport={"width": 1280, "height": 800},
                                  accept_downloads=True, bypass_csp=True)
    tab = context.new_page()
    errors: list[str] = []
    tab.on("pageerror", lambda exc: errors.append(str(exc)))
    tab.goto(live_server + "/")
    tab.wait_for_selector("body[data-ready=true]", timeout=15_000)
    yield tab
    context.close()
    assert not errors, f"errors in the page: {errors}"


@pytest.fixture(scope="session")
def screenshots() -> Path:
    """Where browser tests save screenshots (git-ignored): $PLATEFLOW_ARTIFACTS/screenshots."""
    base = Path(os.environ.get("PLATEFLOW_ARTIFACTS", REPO / "artifacts"))
    path = base / "screenshots"
    path.mkdir(parents=True, exist_ok=True)
    return path
