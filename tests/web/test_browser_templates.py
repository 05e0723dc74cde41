"""Browser tests of where a run starts: files, named templates in the store, examples."""

from __future__ import annotations

from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

REPO = Path(__file__).resolve().parents[2]
TEXT = ("Nitrite check\n"
        "1. Pipette 50 µL of each sample into the wells.\n"
        "2. Add 50 µL of Griess reagent to every well.\n"
        "3. Incubate for 10 minutes at room temperature.\n"
        "4. Read the absorbance at 540 nm.\n")


def _axe(page, view: str) -> None:
    from conftest import axe_violations

    problems = axe_violations(page)  # None: not installed, test_browser_axe says why it skips
    assert not problems, f"axe on {view}:\n" + "\n".join(problems)


def _preset(page) -> int:
    page.click("#tab-layout")
    page.fill("#preset-levels", "4")
    page.fill("#preset-samples", "3")
    page.click("#apply-preset")
    page.wait_for_selector(".well.sample")
    wells = page.locator(".well.sample, .well.calibrant, .well.blank").count()
    page.click("#tab-protocol")
    return wells


def test_an_example_is_one_click_away_and_the_review_opens_by_itself(page):
    assert page.locator("#examples").is_visible()
    buttons = page.locator("#example-list button")
    assert buttons.count() >= 5
    assert len(set(buttons.all_text_contents())) == buttons.count()  # each says which
    page.click('#example-list [data-example="bradford"]')
    page.wait_for_function("document.querySelector('#protocol-text').value.length > 100")
    assert "bradford" in page.input_value("#protocol-text").lower()
    assert "wells" in page.text_content("#layout-summary")
    assert "example" in page.text_content("#template-status")
    page.click("#tab-layout")
    assert page.locator(".well.calibrant").count() > 5  # its layout is drawn
    page.click("#tab-protocol")
    page.click("#translate")
    # The review opens by itself when the job ends, no click on "Open review".
    page.wait_for_selector("#view-review.active #verdict [data-outcome]", timeout=90_000)
    assert "#/review/" in page.url


def test_the_protocol_and_the_layout_download_as_files(page, tmp_path):
    page.fill("#protocol-text", TEXT)
    wells = _preset(page)
    page.fill("#template-name", "nitrite check")
    with page.expect_download() as text_download:
        page.click("#download-protocol")
    assert text_download.value.suggested_filename == "nitrite_check.txt"
    saved = tmp_path / "p.txt"
    text_download.value.save_as(saved)
    assert saved.read_text(encoding="utf-8") == TEXT
    with page.expect_download() as csv_download:
        page.click("#download-layout")
    csv = tmp_path / "l.csv"
    csv_download.value.save_as(csv)
    lines = csv.read_text(encoding="utf-8").strip().splitlines()
    assert lines[0].startswith("well,role") and len(lines) - 1 == wells


def test_an_empty_text_is_not_saved_as_a_file(page):
    page.fill("#protocol-text", "")
    page.click("#download-protocol")
    assert "protocol text is empty" in page.text_content("#error-panel")


def test_a_template_is_kept_over_a_reload_opens_replaces_and_deletes(page):
    assert page.locator("#templates-empty").is_visible()
    page.fill("#protocol-text", TEXT)
    wells = _preset(page)
    page.select_option("#attempts", "1")
    page.fill("#template-name", "Griess  nitrite")
    page.click("#save-template")
    page.wait_for_selector("#template-list li")
    assert page.text_content("#template-list .template-name") == "Griess nitrite"
    _axe(page, "the protocol view with a template")

    page.reload()
    page.wait_for_selector("body[data-ready=true]")
    page.wait_for_selector("#template-list li")  # from the run store, not the draft
    page.fill("#protocol-text", "something else")
    page.click("#tab-layout")
    page.click("#clear-layout")
    page.click("#tab-protocol")
    page.select_option("#attempts", "3")
    page.click("button[aria-label='Open template Griess nitrite']")
    page.wait_for_function("document.querySelector('#protocol-text').value.startsWith('Nitrite')")
    assert page.input_value("#protocol-text") == TEXT
    assert page.input_value("#attempts") == "1"
    assert f"{wells} wells" in page.text_content("#layout-summary")

    # The same name asks before it replaces.
    page.fill("#protocol-text", TEXT + "5. Shake the plate.\n")
    page.click("#save-template")
    assert page.text_content("#save-template") == "Replace template"
    assert "exists" in page.text_content("#template-status")
    page.click("#save-template")
    page.wait_for_function("document.querySelector('#template-status').textContent"
                           ".startsWith('replaced')")
    assert page.locator("#template-list li").count() == 1

    # Delete takes two clicks.
    page.click("button[aria-label='Delete template Griess nitrite']")
    assert page.locator("#template-list li").count() == 1
    page.click("button[aria-label='Click again to delete template Griess nitrite']")
    page.wait_for_selector("#templates-empty:not([hidden])")
    assert page.locator("#template-list li").count() == 0
