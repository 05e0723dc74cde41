"""Browser tests of issue 16 (a finding's source line in the protocol text): each finding with
a line number has a control that opens the Protocol view with exactly that line selected."""

from __future__ import annotations

import pytest
from conftest import run_to_review
from test_browser_axe import axe  # noqa: F401  (the fixture: axe-core on the page)

pytestmark = pytest.mark.browser

# A stop added after the only read: the assay checks report it on the stop's line (5 here).
LATE_STOP = ("Colour plate, stop too late\n"
             "Keep the substrate in the dark.\n"
             "1. Dispense 50 µL of TMB substrate into each well.\n"
             "2. Measure the absorbance at 450 nm.\n"
             "3. Pipette 50 µL of stop solution into all wells.\n")
# The same mistake far down a long text, so the line must also be scrolled into view.
LONG = ("Long dye plate\n"
        + "".join(f"Note {n}: keep the bench tidy and label every tube clearly.\n"
                  for n in range(1, 41))
        + "1. Add 60 µL of TMB substrate to every well.\n"
        + "2. Read the absorbance at 450 nm.\n"
        + "3. Add 60 µL of stop solution to every well.\n")
OTHER = ("Second dye plate\n"
         "1. Pipette 50 µL of dye solution into every well.\n"
         "2. Read the absorbance at 620 nm.\n")


def line_number(text: str, needle: str) -> int:
    """The 1-based number of the one line of ``text`` that holds ``needle``."""
    hits = [n for n, line in enumerate(text.split("\n"), 1) if needle in line]
    assert len(hits) == 1, hits
    return hits[0]


def selection(page) -> dict:
    return page.evaluate("""() => { const t = document.querySelector('#protocol-text');
        return {start: t.selectionStart, end: t.selectionEnd, focused: document.activeElement === t,
                text: t.value.slice(t.selectionStart, t.selectionEnd), top: t.scrollTop,
                height: t.clientHeight, scroll: t.scrollHeight}; }""")


def line_is_visible(page) -> bool:
    """Whether the selected line lies inside the textarea's visible part, and the textarea in
    the window (measured in an unattached copy of the textarea at the same width)."""
    return page.evaluate("""() => { const t = document.querySelector('#protocol-text');
        const c = document.createElement('textarea'); c.className = t.className;
        c.style.cssText = 'position:absolute;left:-9999px;height:0;min-height:0';
        c.style.width = `${t.clientWidth}px`;
        c.value = t.value.slice(0, t.selectionStart); t.parentNode.append(c);
        const y = c.scrollHeight; c.remove(); const box = t.getBoundingClientRect();
        return y > t.scrollTop && y <= t.scrollTop + t.clientHeight
            && box.top < innerHeight && box.bottom > 0; }""")


def assert_line_selected(page, text: str, line: int) -> dict:
    page.wait_for_selector("#view-protocol.active")
    assert page.evaluate("location.hash") == "#/protocol"
    assert page.get_attribute("#tab-protocol", "aria-selected") == "true"
    assert not page.locator("#view-review").is_visible()
    lines = text.split("\n")
    start = sum(len(x) + 1 for x in lines[:line - 1])
    got = selection(page)
    assert got["focused"]
    assert (got["start"], got["end"]) == (start, start + len(lines[line - 1]))
    assert got["text"] == lines[line - 1]
    return got


@pytest.mark.parametrize("text", [LATE_STOP, LONG], ids=["short", "long"])
def test_show_line_selects_exactly_the_finding_line_in_the_protocol(page, axe, text):  # noqa: F811
    run_to_review(page, text)
    line = line_number(text, "stop solution")
    control = page.locator(f'#review-findings button.show-line[data-line="{line}"]')
    assert control.count() >= 1, page.text_content("#review-findings")
    assert control.first.text_content() == f"show line {line} in the protocol"
    axe("review with its findings")
    control.first.click()
    got = assert_line_selected(page, text, line)
    if text is LONG:  # the line is below the first screen: it was scrolled to
        assert got["scroll"] > got["height"] and got["top"] > 0
    assert line_is_visible(page)
    axe("protocol with the line selected")


def test_show_line_works_by_keyboard(page):
    run_to_review(page, LATE_STOP)
    line = line_number(LATE_STOP, "stop solution")
    page.locator(f'#review-findings button.show-line[data-line="{line}"]').first.focus()
    page.keyboard.press("Enter")
    assert_line_selected(page, LATE_STOP, line)


def test_show_line_loads_the_run_text_when_the_editor_holds_other_text(page):
    run_id = run_to_review(page, LATE_STOP)
    page.click("#tab-protocol")
    page.fill("#protocol-text", OTHER)  # the user went on typing after the run
    page.goto(page.url.split("#")[0] + f"#/review/{run_id}")
    page.wait_for_selector("#view-review.active #review-findings button.show-line")
    line = line_number(LATE_STOP, "stop solution")
    page.locator(f'#review-findings button.show-line[data-line="{line}"]').first.click()
    assert_line_selected(page, LATE_STOP, line)  # the run's line, not line 5 of OTHER
    assert run_id in page.text_content("#editing")
