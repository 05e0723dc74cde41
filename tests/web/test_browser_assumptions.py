"""Browser test: the review lists the compiler's assumptions beside the verdict."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.browser

SHAKEN = ("Shaken incubation check\n"
          "1. Add 100 µL of colour developer to each well.\n"
          "2. Incubate for 30 minutes at 37 °C with shaking at 500 rpm.\n"
          "3. Read the absorbance at 450 nm.\n")
PLAIN = ("Plain read check\n"
         "1. Add 100 µL of colour developer to each well.\n"
         "2. Wash 2 times with 200 µL of wash buffer.\n")


def review_of(page, text: str) -> None:
    page.click("#tab-protocol")
    page.fill("#protocol-text", text)
    before = page.text_content("#review-title")
    turns = page.locator("#thread .turn.final").count()
    page.click("#translate")
    page.wait_for_function(
        f"document.querySelectorAll('#thread .turn.final').length > {turns}", timeout=60_000)
    page.wait_for_function(f"document.querySelector('#review-title').textContent !== {before!r}")
    page.wait_for_selector("#view-review.active #verdict [data-verdict]")  # opens by itself


def test_review_shows_assumptions_and_hides_the_box_without_them(page):
    review_of(page, SHAKEN)
    box = page.locator("#assumptions")
    assert box.is_visible()
    assert box.locator(".title").text_content().startswith("Assumptions (2)")
    items = box.locator("li").all_text_contents()
    assert items[0].startswith("platform limitstep 2 incubate: stated shaking at 500 rpm at 37 °C")
    assert "lid not stated" in items[1]
    assert box.locator("li").first.get_attribute("data-step") == "1"

    review_of(page, PLAIN)
    assert not page.locator("#assumptions").is_visible()
    assert page.locator("#assumptions li").count() == 0
