"""axe-core on every view of the page, plus the accessibility points axe cannot see.

axe.min.js comes from the npm package ``axe-core`` (``npm install axe-core`` in the
repository, or $PLATEFLOW_AXE naming the file); without it the axe tests skip.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

REPO = Path(__file__).resolve().parents[2]
SHORT = ("Quick colour check\n"
         "1. Add 100 µL of TMB substrate to each well.\n"
         "2. Incubate for 15 minutes at room temperature.\n"
         "3. Read the absorbance at 650 nm.\n")


def axe_script() -> Path | None:
    for candidate in (os.environ.get("PLATEFLOW_AXE", ""),
                      REPO / "node_modules" / "axe-core" / "axe.min.js"):
        if candidate and Path(candidate).is_file():
            return Path(candidate)
    return None


@pytest.fixture
def axe(page):
    script = axe_script()
    if script is None:
        pytest.skip("axe-core not installed (npm install axe-core, or set PLATEFLOW_AXE)")

    def check(view: str) -> None:
        if not page.evaluate("typeof window.axe !== 'undefined'"):
            page.add_script_tag(path=str(script))
        result = page.evaluate("axe.run(document, {resultTypes: ['violations']})")
        problems = [f"{v['id']} ({v['impact']}): {v['help']} -> "
                    + "; ".join(n["target"][0] if isinstance(n["target"][0], str)
                                else str(n["target"]) for n in v["nodes"][:4])
                    for v in result["violations"]]
        assert not problems, f"axe on the {view} view:\n" + "\n".join(problems)

    return check


def translate_to_review(page) -> None:
    page.fill("#protocol-text", SHORT)
    page.click("#translate")
    page.wait_for_selector("#view-review.active #verdict [data-outcome]", timeout=60_000)


def test_axe_finds_no_violation_on_any_view(page, axe):
    axe("protocol (empty)")
    page.click("#tab-layout")
    page.click("#apply-preset")
    page.wait_for_selector(".well.sample")
    axe("layout")
    page.click("#tab-protocol")
    translate_to_review(page)
    axe("review")
    page.click("#tab-protocol")
    axe("protocol (with a thread)")
    page.click("#tab-runs")
    page.wait_for_selector("#runs-body tr")
    axe("runs")


def test_tabs_expose_selection_focus_moves_to_the_review_and_open_buttons_differ(page):
    assert page.locator("h1").count() == 1
    assert page.get_attribute("#tab-protocol", "aria-selected") == "true"
    assert page.get_attribute('#roles [data-role="calibrant"]', "aria-pressed") == "true"
    translate_to_review(page)
    page.wait_for_function("document.activeElement && document.activeElement.id === "
                           "'review-title'")
    assert page.get_attribute("#tab-review", "aria-selected") == "true"
    assert page.get_attribute("#tab-protocol", "aria-selected") == "false"
    page.click("#tab-protocol")
    translate_to_review(page)
    page.click("#tab-runs")
    page.wait_for_selector("#runs-body tr >> nth=1")
    names = page.eval_on_selector_all(
        "#runs-body button", "ns => ns.map(n => n.getAttribute('aria-label'))")
    assert len(names) == len(set(names)) >= 4
    page.keyboard.press("Tab")
    # scroll boxes of the review can be reached (and so scrolled) by keyboard
    page.click("#tab-review")
    assert page.get_attribute(".steps.card", "tabindex") == "0"
    assert page.locator(".cmds[tabindex='0']").count() == page.locator(".cmds").count()


def test_focus_rings_are_visible_on_the_file_pickers(page):
    page.focus("#protocol-file")
    outline = page.eval_on_selector(".file-button", "n => getComputedStyle(n).outlineStyle")
    assert outline != "none"
