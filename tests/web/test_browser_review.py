"""Browser tests of issue 16: a review that cannot change under the reviewer, state in the
URL, by-hand work in plain sight, 800 px, the plate by keyboard, waiting without a timer."""

from __future__ import annotations

import json
from pathlib import Path

import httpx
import pytest
from conftest import ELISA_384, run_to_review

pytestmark = pytest.mark.browser

SHORT = ("Quick colour check\n"
         "1. Add 100 µL of TMB substrate to each well.\n"
         "2. Incubate for 15 minutes at room temperature.\n"
         "3. Read the absorbance at 650 nm.\n")
OTHER = ("Second dye plate\n"
         "1. Pipette 50 µL of dye solution into every well.\n"
         "2. Leave the plate for 10 minutes at room temperature.\n"
         "3. Read the absorbance at 620 nm.\n")


def run_count(live_server: str) -> int:
    return len(httpx.get(live_server + "/api/runs").json()["runs"])


# --- 1. review integrity ----------------------------------------------------------------

# The user opens an earlier run (a) before the answer to Translate is back, (b) while the
# job runs: either way the job's result must not replace the review. The held requests make
# each moment certain (the flaky form of this test waited only for the disabled button, so
# it tested (a) or (b) by chance, and (a) replaced the review).
@pytest.mark.parametrize("held_url", ["**/api/translate", "**/api/jobs/*/wait*"],
                         ids=["before-the-job-starts", "while-the-job-runs"])
def test_an_opened_earlier_run_is_not_replaced_when_a_job_finishes(page, live_server, held_url):
    first = run_to_review(page, SHORT)
    held: list = []

    def hold(route) -> None:  # the request waits until the test lets it through
        held.append(route)

    page.route(held_url, hold)
    page.click("#tab-protocol")
    page.fill("#protocol-text", OTHER)
    page.click("#translate")
    page.wait_for_function("document.querySelector('#translate').disabled")
    if "wait" in held_url:
        page.wait_for_function("sessionStorage.getItem('plateflow.job')")  # the job is followed
    page.goto(page.url.split("#")[0] + f"#/review/{first}")  # same page: a hash change
    page.wait_for_function(f"location.hash === '#/review/{first}'")
    assert first in page.text_content("#review-title")
    for _ in range(100):  # the held request has reached the route (it may still be on its way)
        if held:
            break
        page.wait_for_timeout(50)
    assert held, f"no request to {held_url} was made"
    for route in held:
        route.continue_()
    page.unroute(held_url, hold)
    page.wait_for_selector("#thread .turn.note", state="attached", timeout=60_000)
    assert "still shows run " + first in page.text_content("#thread .turn.note")
    assert first in page.text_content("#review-title")  # still the run the user opened
    assert page.evaluate("location.hash") == f"#/review/{first}"
    assert page.is_enabled("#translate")  # the job is over; only the review stayed


def test_approval_names_run_and_digest_and_a_stale_digest_is_refused(page, live_server):
    run_id = run_to_review(page, SHORT)
    view = httpx.get(f"{live_server}/api/runs/{run_id}").json()
    page.fill("#approver", "Dr. Lee")
    if view["verification"]["outcome"] == "needs_review":
        for box in page.locator("#review-findings input[data-warning]").all():
            box.check()
    assert page.is_enabled("#approve")
    with page.expect_request("**/approve") as request:
        page.click("#approve")
    body = json.loads(request.value.post_data)
    assert body["run_id"] == run_id and body["digest"] == view["digest"]
    page.wait_for_function("document.querySelector('#approval').textContent.includes('Dr. Lee')")
    assert view["digest"][:12] in page.text_content("#approval")
    stale = httpx.post(f"{live_server}/api/runs/{run_id}/approve",
                       json={**body, "digest": "a" * 64})
    assert stale.status_code == 409


def test_a_double_click_on_translate_starts_one_job(page, live_server):
    page.fill("#protocol-text", OTHER)
    before = run_count(live_server)
    page.dblclick("#translate")
    page.wait_for_selector("#view-review.active #verdict [data-outcome]", timeout=60_000)
    page.wait_for_timeout(300)
    assert run_count(live_server) == before + 1


# --- 2. state in the URL ----------------------------------------------------------------

def test_views_are_in_the_url_with_history_and_a_review_survives_a_reload(page):
    run_id = run_to_review(page, SHORT)
    assert page.evaluate("location.hash") == f"#/review/{run_id}"
    page.click("#tab-runs")
    assert page.evaluate("location.hash") == "#/runs"
    page.go_back()
    page.wait_for_selector("#view-review.active")
    assert page.get_attribute("#tab-review", "aria-selected") == "true"
    page.reload()
    page.wait_for_selector("body[data-ready=true]")
    page.wait_for_selector("#view-review.active #verdict [data-outcome]")
    assert run_id in page.text_content("#review-title")


def test_a_reload_keeps_the_text_and_layout_and_reattaches_the_running_job(page, live_server):
    page.click("#tab-layout")
    page.click("#apply-preset")
    page.wait_for_selector(".well.calibrant")
    wells = page.locator(".well.calibrant, .well.sample, .well.blank").count()
    page.click("#tab-protocol")
    page.fill("#protocol-text", SHORT)
    held: list = []

    def hold(route) -> None:  # no news reaches the page before it reloads
        held.append(route)

    page.route("**/api/jobs/*/wait*", hold)
    page.click("#translate")
    page.wait_for_function("sessionStorage.getItem('plateflow.job')")
    page.unroute("**/api/jobs/*/wait*", hold)
    page.reload()
    page.wait_for_selector("body[data-ready=true]")
    assert page.input_value("#protocol-text") == SHORT
    page.wait_for_selector("#view-review.active #verdict [data-outcome]", timeout=60_000)
    assert page.locator("#thread .turn.note").first.text_content().startswith("Reconnected")
    page.click("#tab-layout")
    assert page.locator(".well.calibrant, .well.sample, .well.blank").count() == wells


def test_an_earlier_run_opens_with_its_text_layout_and_options_for_editing(page):
    run_id = run_to_review(page, OTHER)
    page.click("#tab-protocol")
    page.fill("#protocol-text", "something else")
    page.click("#tab-runs")
    page.wait_for_selector("#runs-body tr")
    page.click(f'#runs-body tr[data-run="{run_id}"] button:has-text("Edit")')
    page.wait_for_function(f"location.hash === '#/runs/{run_id}'")
    page.wait_for_selector("#view-protocol.active")
    assert page.input_value("#protocol-text") == OTHER
    assert run_id in page.text_content("#editing")
    again = run_to_review(page, OTHER)
    assert again != run_id


# --- 3. by-hand work --------------------------------------------------------------------

def test_the_review_shows_the_source_plate_where_a_full_plate_s_liquids_stand(page):
    page.click("#tab-layout")
    page.click("#apply-preset")  # standards and samples fill the 96-well plate: 48 liquids
    page.wait_for_selector(".well.sample")
    run_to_review(page, ELISA_384.replace("384-well", "96-well").replace("25 µL", "100 µL")
                  .replace("80 µL", "300 µL"))
    assert not page.locator("#by-hand").is_visible()
    titles = page.locator("#deck .deck-title").all_text_contents()
    assert any(t.startswith("Source plate (slot 10)") for t in titles), titles
    rows = page.locator("#bom table.bom tbody tr").all_text_contents()
    assert any("source plate A1" in row for row in rows), rows


def test_a_layout_the_robot_cannot_hold_shows_a_by_hand_banner_manual_steps_and_bom(
        page, repo: Path, screenshots: Path):
    # A full 384-well plate: 184 liquids, more than the reference robot's troughs and its
    # 96-well source plate hold (a full 96-well plate's 48 liquids fit now).
    page.click("#tab-layout")
    page.click('#plate-size [data-size="384"]')
    page.click("#apply-preset")
    page.wait_for_selector(".well.sample")
    run_to_review(page, ELISA_384)
    banner = page.locator("#by-hand")
    assert banner.is_visible() and "by hand" in banner.text_content()
    assert "samples by hand" not in page.text_content("#assumptions") if \
        page.locator("#assumptions").is_visible() else True
    assert page.locator("#manual li.by-hand").count() >= 1
    assert page.locator("#bom table.by-hand tbody tr").count() > 10
    page.screenshot(path=str(screenshots / "review-by-hand.png"))


# --- 4. 800 px --------------------------------------------------------------------------

@pytest.mark.parametrize("width", [360, 800, 1920])
def test_narrow_screens_keep_tabs_plate_and_review_usable(browser, live_server, width,
                                                          repo: Path):
    context = browser.new_context(viewport={"width": width, "height": 900}, bypass_csp=True)
    page = context.new_page()
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready=true]")
    page.wait_for_selector("#example-list button")  # the empty page with its examples
    assert page.evaluate("document.documentElement.scrollWidth - innerWidth") <= 1
    page.click("#tab-runs")  # reachable, not cut off
    assert page.locator("#view-runs").is_visible()
    page.click("#tab-layout")
    page.click("#apply-preset")
    page.wait_for_selector(".well.sample")
    overflow = page.evaluate("document.documentElement.scrollWidth - innerWidth")
    assert overflow <= 1, f"the page is {overflow} px wider than the window"
    page.locator('.col-hdr[data-col="12"]').scroll_into_view_if_needed()
    assert page.locator('.col-hdr[data-col="12"]').is_visible()
    run_to_review(page, SHORT)
    widths = page.eval_on_selector_all(".step .params dd", "ns => ns.map(n => n.clientWidth)")
    assert widths and min(widths) > 30  # values do not wrap one letter per line
    context.close()


# --- 5. plate editor --------------------------------------------------------------------

def test_plate_keyboard_select_assign_undo_redo_and_the_corner_only_selects(page):
    page.click("#tab-layout")
    page.click(".hdr.corner")
    assert page.locator(".well.calibrant").count() == 0  # nothing overwritten
    assert page.locator(".well.selected").count() == 96
    page.keyboard.press("Escape")
    page.focus("#plate")
    page.click('#roles [data-role="sample"]')
    page.focus("#plate")
    page.keyboard.press("ArrowRight")
    page.keyboard.press("Shift+ArrowDown")
    page.keyboard.press("Shift+ArrowRight")
    page.keyboard.press("Enter")
    page.wait_for_function("document.querySelectorAll('.well.sample').length === 4")
    assert sorted(page.eval_on_selector_all(".well.sample", "ns => ns.map(n => n.dataset.well)")) \
        == ["A2", "A3", "B2", "B3"]
    assert "sample" in page.text_content("#inspector")
    page.keyboard.press("Control+z")
    page.wait_for_function("document.querySelectorAll('.well.sample').length === 0")
    page.keyboard.press("Control+y")
    page.wait_for_function("document.querySelectorAll('.well.sample').length === 4")


# --- 7. waiting -------------------------------------------------------------------------

def test_the_page_long_polls_instead_of_a_fixed_interval(page):
    asked: list[str] = []
    page.on("request", lambda r: asked.append(r.url) if "/api/jobs/" in r.url else None)
    run_to_review(page, SHORT)
    assert asked and all("/wait?" in url for url in asked)
    assert len(asked) <= 12  # one request per piece of news, not one per 400 ms
