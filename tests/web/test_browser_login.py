"""Browser test of a shared server: an author signs in and translates, a reviewer approves.

A real ``plateflow serve --accounts`` (loopback, so the test needs no other address)
with two accounts made by ``plateflow users add``; two browser contexts, so each
account has its own cookies.
"""

from __future__ import annotations

import os
import subprocess
from collections.abc import Iterator
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

REPO_ROOT = Path(__file__).resolve().parents[2]


def check_axe(page, view: str) -> None:
    """axe-core on the page when it is installed (CI installs it; see test_browser_axe)."""
    from conftest import axe_violations

    problems = axe_violations(page)
    assert not problems, f"axe on the {view}:\n" + "\n".join(problems)


ACCOUNTS = {"ada": ("admin", "ada-admin-secret"), "ann": ("author", "ann-author-secret"),
            "rex": ("reviewer", "rex-reviewer-secret")}
ADDED = {"cleo": ("reviewer", "cleo-reviewer-secret")}  # made on the admin page


@pytest.fixture(scope="module")
def shared_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    from conftest import CLI, REPO, _free_port, serving

    home = tmp_path_factory.mktemp("shared-home")
    store = home / "lab.sqlite"
    env = {**os.environ, "PLATEFLOW_HOME": str(home)}
    for key in ("OPENAI_API_KEY", "ANTHROPIC_API_KEY", "PLATEFLOW_CONFIG"):
        env.pop(key, None)
    for name, (role, password) in ACCOUNTS.items():
        made = subprocess.run([*CLI, "users", "add", name, "--role", role, "--password-stdin",
                               "--store", str(store)], input=password + "\n", text=True,
                              capture_output=True, cwd=REPO, env=env, timeout=60)
        assert made.returncode == 0, made.stderr
    port = _free_port()
    with serving(["serve", "--accounts", "--port", str(port), "--store", str(store)],
                 env=env, home=home, port=port, probe="/api/me") as url:
        yield url


def _sign_in(browser, url: str, name: str):
    context = browser.new_context(viewport={"width": 1280, "height": 800}, bypass_csp=True)
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    page.goto(url + "/")
    page.wait_for_url("**/login")  # anonymous: sent to the sign-in page
    page.wait_for_selector("body[data-ready=true]")
    check_axe(page, "login page")
    page.fill("#login-name", name)
    role, password = {**ACCOUNTS, **ADDED}[name]
    page.fill("#login-password", password)
    page.click("#login-submit")
    page.wait_for_url(url + "/")
    page.wait_for_selector("body[data-ready=true]", timeout=15_000)
    page.wait_for_selector("#account-name")
    assert page.text_content("#account-name") == f"{name} · {role}"
    return context, page, errors


def test_author_translates_and_a_reviewer_approves(browser, shared_server: str, repo: Path,
                                                   screenshots: Path):
    context, page, errors = _sign_in(browser, shared_server, "ann")
    page.click("#tab-protocol")
    page.fill("#protocol-text", (repo / "examples" / "elisa_kit_manual.txt").read_text(
        encoding="utf-8"))
    page.click("#translate")
    page.wait_for_selector("#view-review.active #verdict [data-outcome]", timeout=60_000)
    run_id = page.evaluate("state.run.run_id")
    assert page.input_value("#approver") == "ann" and page.is_editable("#approver") is False
    page.click("#approve")  # an author may not approve: the server says so
    page.wait_for_selector("#error-panel:not([hidden])")
    assert "needs the reviewer role" in page.text_content("#error-message")
    assert page.locator("#audit-link").count() == 0  # the audit view is for reviewers
    context.close()
    assert not errors, errors

    context, page, errors = _sign_in(browser, shared_server, "rex")
    page.click("#tab-runs")
    page.wait_for_selector(f'#runs-body tr[data-run="{run_id}"]')
    page.click(f'#runs-body tr[data-run="{run_id}"] button:has-text("Open")')
    page.wait_for_selector('#verdict [data-verdict="passed"]')
    assert page.input_value("#approver") == "rex"
    page.click("#approve")
    page.wait_for_function("document.querySelector('#approval').textContent.includes('rex')")
    assert page.is_disabled("#approve")
    check_axe(page, "review with the sign-off controls")
    page.screenshot(path=str(screenshots / "approved-by-reviewer.png"))

    page.click("#audit-link")
    page.wait_for_url("**/audit")
    page.wait_for_selector("body[data-ready=true]")
    rows = page.locator("#audit-table tbody tr").all_text_contents()
    assert any("ann" in r and "translate" in r and run_id in r for r in rows)
    assert any("rex" in r and "approve" in r and run_id in r for r in rows)
    assert "intact" in page.text_content("#audit-chain")
    check_axe(page, "audit view")
    page.screenshot(path=str(screenshots / "audit-trail.png"))
    page.goto(shared_server + "/")
    page.wait_for_selector("#sign-out")
    page.click("#sign-out")
    page.wait_for_url("**/login")
    context.close()
    assert not errors, errors


def test_an_admin_adds_an_account_makes_a_token_and_allows_self_approval(
        browser, shared_server: str, screenshots: Path):
    context, page, errors = _sign_in(browser, shared_server, "ada")
    page.click("#admin-link")
    page.wait_for_url("**/admin")
    page.wait_for_selector("body[data-ready=true]")
    assert page.locator("#users-table tbody tr").count() == len(ACCOUNTS)
    page.fill("#new-name", "cleo")
    page.select_option("#new-role", "reviewer")
    page.fill("#new-password", "cleo-reviewer-secret")
    page.click("#add-user button[type=submit]")
    page.wait_for_selector('#users-table tr[data-user="cleo"]')
    page.click('#users-table tr[data-user="cleo"] button')
    page.wait_for_function("document.querySelector('#token-once').textContent.includes('pf_')")
    page.check("#self-approval")
    page.wait_for_function(
        "document.querySelector('#admin-status').textContent === 'self-approval allowed'")
    check_axe(page, "admin view")
    page.screenshot(path=str(screenshots / "admin-accounts.png"))
    context.close()
    assert not errors, errors
    # The new account signs in with the password the admin gave it.
    context, page, errors = _sign_in(browser, shared_server, "cleo")
    context.close()
