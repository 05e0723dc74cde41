"""Browser test of the form for values a text leaves out: the value goes into a new run,
and that run's review shows it as the user's."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.browser

NO_VOLUME = ("Dye test without a volume\n"
             "1. Add the blue dye to each well.\n"
             "2. Read the absorbance at 620 nm.\n")


def _review(page) -> str:
    page.wait_for_selector("#view-review.active #verdict [data-outcome]", timeout=60_000)
    return page.evaluate("location.hash").split("/")[-1]


def test_a_missing_value_typed_in_the_review_makes_a_new_run_that_shows_it_as_yours(page):
    page.fill("#protocol-text", NO_VOLUME)
    page.click("#translate")
    first = _review(page)
    assert page.locator("#user-values").is_hidden()
    page.click("#values-box summary")
    page.select_option("#value-step", "1")
    page.select_option("#value-param", "volume")
    page.fill("#value-text", "80 uL")
    page.click("#value-add")
    assert "1.volume=80 uL" in page.text_content("#value-list")
    page.click("#values-rerun")
    page.wait_for_function(f"!location.hash.endsWith({first!r}) && "
                           "location.hash.startsWith('#/review/')", timeout=60_000)
    second = _review(page)
    assert second != first
    page.wait_for_selector("#user-values:not([hidden])")
    assert "80 uL" in page.text_content("#user-values")
    assert "not in the text" in page.text_content("#user-values")
