"""Browser tests of protocol chat, review and runs against a live `plateflow serve`."""

from __future__ import annotations

from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

IMPOSSIBLE = ("Plate overfill check\n"
              "1. Add 500 µL of sample to each well of the 96-well plate.\n"
              "2. Read the absorbance at 450 nm.\n")


def translate(page, text: str) -> None:
    page.click("#tab-protocol")
    page.fill("#protocol-text", text)
    turns = page.locator("#thread .turn.final, #thread .turn.failed").count()
    page.click("#translate")
    page.wait_for_function(
        f"document.querySelectorAll('#thread .turn.final, #thread .turn.failed').length > {turns}",
        timeout=60_000)
    if page.locator("#thread .turn.final").count() > turns:  # the review opens by itself
        page.wait_for_selector("#view-review.active #verdict [data-outcome]")
        page.click("#tab-protocol")


def test_bundled_elisa_translates_passes_and_is_approved(page, repo: Path, screenshots: Path):
    page.click("#tab-layout")
    page.set_input_files("#layout-file", str(repo / "examples" / "elisa_kit_manual_layout.csv"))
    page.wait_for_selector(".well.calibrant")
    text = (repo / "examples" / "elisa_kit_manual.txt").read_text(encoding="utf-8")
    translate(page, text)

    final = page.locator("#thread .turn.final").last
    assert final.locator(".badge:not([data-outcome])").text_content() == "1st pass"
    attempt = page.locator("#thread .turn.attempt").last
    titles = attempt.locator(".section-title").all_text_contents()
    assert any(t.startswith("MANUAL") for t in titles)
    assert any(t.startswith("INSTRUMENT") for t in titles)
    assert attempt.locator(".instrument-steps li").count() > 3
    page.screenshot(path=str(screenshots / "protocol-chat.png"))

    final.locator("button", has_text="Open review").click()
    page.wait_for_selector('#verdict [data-verdict="passed"]')
    block = page.locator(".cmds").first
    assert block.locator("li").count() > 0
    assert block.locator(".rule").first.text_content()[0].isdigit()  # e.g. "1.1 well grouping"
    assert page.locator(".step .source mark").count() > 0  # source sentences highlighted
    assert page.locator("#bom tbody tr").count() > 0
    assert page.locator("#deck .slot").count() >= 9
    assert page.locator("#downloads a.verified").count() >= 3
    page.screenshot(path=str(screenshots / "review.png"))

    assert page.is_enabled("#approve")
    page.fill("#approver", "Dr. Ada Kim")
    page.click("#approve")
    page.wait_for_function("document.querySelector('#approval').textContent.includes('Ada Kim')")
    assert page.is_disabled("#approve")

    with page.expect_download() as download_info:
        page.click('#downloads a[data-name="commands.json"]')
    assert download_info.value.suggested_filename.endswith("-commands-verified.json")

    page.click("#tab-runs")
    page.wait_for_selector("#runs-body tr")
    assert "approved" in page.locator("#runs-body tr").first.text_content()
    page.screenshot(path=str(screenshots / "runs.png"))


def test_a_protocol_with_markup_renders_as_text(page, screenshots: Path):
    text = ("<script>window.__pwned = 1</script> Kit <img src=x onerror=\"window.__pwned=2\">\n"
            "1. Add 100 µL of <b>assay buffer</b> to each well.\n"
            "2. Read the absorbance at 450 nm.\n")
    translate(page, text)
    echo = page.locator("#thread .protocol-echo").last.text_content()
    assert "<script>window.__pwned = 1</script>" in echo
    assert page.evaluate("window.__pwned") is None
    assert page.locator("#thread script, #thread img, #thread .turn b").count() == 0
    page.screenshot(path=str(screenshots / "markup-as-text.png"))


def test_an_impossible_volume_shows_the_rejection(page, screenshots: Path):
    translate(page, IMPOSSIBLE)
    final = page.locator("#thread .turn.final").last
    assert final.locator(".badge:not([data-outcome])").text_content() == "final fail"
    finding = page.locator("#thread .turn.attempt").last.locator(".findings li").first
    assert "500" in finding.text_content()
    final.locator("button", has_text="Open review").click()
    page.wait_for_selector('#verdict [data-verdict="failed"]')
    reason = page.text_content("#verdict .reason")
    assert "500" in reason and "360" in reason
    assert page.is_disabled("#approve")
    assert page.locator("#downloads a.verified").count() == 0
    assert "NOT verified" in page.text_content("#downloads")
    page.screenshot(path=str(screenshots / "rejected.png"))


def test_server_errors_show_in_the_error_panel(page):
    page.click("#tab-protocol")
    page.fill("#protocol-text", "   ")
    page.click("#translate")
    page.wait_for_selector("#error-panel:not([hidden])")
    assert "empty" in page.text_content("#error-message")
