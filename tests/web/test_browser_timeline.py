"""Browser test of the review's step timeline: the run's plate step by step."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.browser

TWO_ADDS = ("Two reagents\n"
            "1. Add 40 µL of buffer A to each well.\n"
            "2. Add 60 µL of buffer B to each well.\n"
            "3. Read the absorbance at 450 nm.\n")


def _volumes(page) -> list[float]:
    return page.eval_on_selector_all("#run-plate .mwell", "ns => ns.map(n => +n.dataset.ul)")


def test_the_timeline_fills_the_wells_step_by_step_by_keyboard(page):
    page.click("#tab-layout")
    page.fill("#preset-levels", "3")
    page.fill("#preset-samples", "2")
    page.click("#apply-preset")
    page.wait_for_selector(".well.sample")
    used = page.locator(".well.sample, .well.calibrant, .well.blank").count()
    page.click("#tab-protocol")
    page.fill("#protocol-text", TWO_ADDS)
    page.click("#translate")
    page.wait_for_selector("#view-review.active #timeline:not([hidden])", timeout=60_000)
    assert page.eval_on_selector("#timeline-step", "e => e.value === e.max")  # the end first
    assert "move the slider" in page.text_content("#timeline-label")
    assert not page.locator("#run-plate.timeline-on").count()  # the roles, until it moves
    page.focus("#timeline-step")
    page.keyboard.press("Home")
    assert page.text_content("#timeline-label").startswith("before the run")
    start = _volumes(page)
    page.keyboard.press("ArrowRight")
    first = _volumes(page)
    assert page.text_content("#timeline-label").startswith("after #1 ")
    page.keyboard.press("ArrowRight")
    second = _volumes(page)
    held = [v for v in second if v > 0]
    assert len(held) == used  # every used well, no other
    assert max(start) < max(first) < max(second)  # each add raises what the wells hold
    page.keyboard.press("End")
    assert page.get_attribute("#timeline-step", "aria-valuetext").startswith("after #")
