"""Screenshots of every view at 800 and 1280 px for docs/screenshots/ (PLATEFLOW_DOC_SHOTS=1).

They are for people to look at, not assertions; the test only checks that each view
fits the window's width.  Without the variable they go to the artifacts folder.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("width", [800, 1280])
def test_screenshots_of_every_view(browser, live_server, repo: Path, screenshots: Path, width):
    folder = REPO / "docs" / "screenshots" if os.environ.get("PLATEFLOW_DOC_SHOTS") \
        else screenshots
    context = browser.new_context(viewport={"width": width, "height": 800}, bypass_csp=True)
    page = context.new_page()
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready=true]")
    page.wait_for_selector("#example-list button")  # the empty page: try an example
    page.locator("#examples").scroll_into_view_if_needed()
    page.screenshot(path=str(folder / f"web-start-{width}.png"))
    page.click("#tab-layout")
    page.click("#apply-preset")
    page.wait_for_selector(".well.sample")
    page.click('#drag-mode [data-mode="select"]')  # a named group on the blanks
    page.click('#plate .well[data-well="H1"]')
    page.keyboard.down("Shift")
    page.click('#plate .well[data-well="H2"]')
    page.keyboard.up("Shift")
    page.fill("#group-name", "NSB")
    page.click("#name-group")
    page.wait_for_selector('#plate .well.grouped[data-well="H2"]')
    page.click('#drag-mode [data-mode="assign"]')
    page.screenshot(path=str(folder / f"web-layout-{width}.png"))
    page.click("#tab-protocol")
    page.fill("#protocol-text", (repo / "examples" / "elisa_kit_manual.txt").read_text(
        encoding="utf-8"))
    page.click("#translate")
    page.wait_for_selector("#view-review.active #verdict [data-outcome]", timeout=60_000)
    page.screenshot(path=str(folder / f"web-review-{width}.png"))
    page.click('#run-plate .mwell[data-well="H1"]')  # the well inspector of the review
    page.wait_for_selector("#run-well table.well-moves")
    page.evaluate("document.querySelector('#run-plate-card').scrollIntoView({block: 'start'})")
    page.focus("#timeline-step")  # the step timeline, half way through the run
    for _ in range(6):
        page.keyboard.press("ArrowLeft")
    page.screenshot(path=str(folder / f"web-review-plate-{width}.png"))
    page.click("#tab-protocol")
    page.fill("#template-name", "Leptin ELISA, 7 levels")
    page.click("#save-template")
    if page.text_content("#save-template") == "Replace template":  # the other width's
        page.click("#save-template")
    page.wait_for_function("document.querySelector('#template-status').textContent"
                           ".match(/^(saved|replaced)/)")
    page.screenshot(path=str(folder / f"web-protocol-{width}.png"))
    page.click("#tab-runs")
    page.wait_for_selector("#runs-body tr")
    page.screenshot(path=str(folder / f"web-runs-{width}.png"))
    for view in ("protocol", "layout", "review", "runs"):
        page.click(f"#tab-{view}")
        assert page.evaluate("document.documentElement.scrollWidth - innerWidth") <= 1, view
    context.close()
