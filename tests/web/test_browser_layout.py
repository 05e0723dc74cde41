"""Browser test of the plate-layout editor against a live `plateflow serve` (Playwright)."""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.model.layout_io import parse_layout_csv

pytestmark = pytest.mark.browser


def drag(page, start: str, end: str) -> None:
    """Press the mouse on one well, move over the plate to another, release."""
    a = page.locator(f'.well[data-well="{start}"]').bounding_box()
    b = page.locator(f'.well[data-well="{end}"]').bounding_box()
    page.mouse.move(a["x"] + a["width"] / 2, a["y"] + a["height"] / 2)
    page.mouse.down()
    page.mouse.move(b["x"] + b["width"] / 2, b["y"] + b["height"] / 2, steps=8)
    page.mouse.up()


def plate_state(page) -> dict[str, tuple[str, str]]:
    """well -> (role class, label) for every assigned well shown on the grid."""
    found = page.eval_on_selector_all(
        ".well.blank, .well.calibrant, .well.sample, .well.control",
        """nodes => Object.fromEntries(nodes.map(n => [n.dataset.well,
              [['blank', 'calibrant', 'sample', 'control'].find(r => n.classList.contains(r)),
               (n.querySelector('.lbl') || {}).textContent || '']]))""")
    return {well: tuple(cell) for well, cell in found.items()}


def test_draw_export_reimport_gives_the_same_wells(page, tmp_path: Path, screenshots: Path):
    page.click("#tab-layout")
    page.click('#roles [data-role="calibrant"]')
    page.fill("#concentration", "1000")
    page.select_option("#replicates", "2")
    drag(page, "A1", "D2")
    page.wait_for_selector('.well.calibrant[data-well="D2"]')
    page.click('#roles [data-role="sample"]')
    page.fill("#prefix", "FBS")
    drag(page, "A3", "B6")
    page.wait_for_selector('.well.sample[data-well="B6"]')
    page.click('#roles [data-role="blank"]')
    page.click('.row-hdr[data-row="H"]')
    page.wait_for_selector('.well.blank[data-well="H12"]')

    drawn = plate_state(page)
    assert {w for w, (role, _) in drawn.items() if role == "calibrant"} == {
        f"{r}{c}" for r in "ABCD" for c in (1, 2)}
    assert drawn["A1"] == ("calibrant", "L1") and drawn["D2"] == ("calibrant", "L4")
    assert drawn["A3"] == drawn["A4"] == ("sample", "FBS1")
    assert drawn["B6"] == ("sample", "FBS4")
    assert len([w for w, (role, _) in drawn.items() if role == "blank"]) == 12
    assert page.locator("#group-layer .grp").count() > 0  # the 4-channel groups are drawn
    page.screenshot(path=str(screenshots / "layout-editor.png"))

    with page.expect_download() as download_info:
        page.click("#export-layout")
    saved = tmp_path / "drawn.csv"
    download_info.value.save_as(saved)
    layout = parse_layout_csv(saved.read_text(encoding="utf-8"))
    assert {w.well for w in layout.wells} == set(drawn)
    assert {w.well: w.liquid() for w in layout.wells}["B2"] == "calibrant 2"

    page.click("#clear-layout")
    page.wait_for_function("document.querySelectorAll('.well.calibrant').length === 0")
    assert plate_state(page) == {}

    page.set_input_files("#layout-file", str(saved))
    page.wait_for_selector('.well.calibrant[data-well="A1"]')
    assert plate_state(page) == drawn
    assert "imported drawn.csv" in page.text_content("#layout-status")


def test_preset_and_384_plate(page, screenshots: Path):
    page.click("#tab-layout")
    page.click("#apply-preset")
    page.wait_for_selector('.well.sample[data-well="H12"]')
    assert plate_state(page)["H1"] == ("blank", "B")
    page.screenshot(path=str(screenshots / "layout-preset-96.png"))
    page.click('#plate-size [data-size="384"]')
    page.wait_for_selector('.well[data-well="P24"]')
    page.click('#roles [data-role="control"]')
    page.click('.col-hdr[data-col="24"]')
    page.wait_for_selector('.well.control[data-well="P24"]')
    assert plate_state(page)["A24"][1] == "QC1"
    page.click('#plate-size [data-size="96"]')  # the 96 layout is kept while away
    page.wait_for_selector('.well.sample[data-well="H12"]')
    assert "96-well" in page.text_content("#layout-summary")


def test_a_bad_csv_shows_the_error_panel(page, tmp_path: Path):
    page.click("#tab-layout")
    bad = tmp_path / "bad.csv"
    bad.write_text("well,role\nA1,blank\nA1,sample\n", encoding="utf-8")
    page.set_input_files("#layout-file", str(bad))
    page.wait_for_selector("#error-panel:not([hidden])")
    assert "duplicate well A1" in page.text_content("#error-message")


def test_named_groups_are_drawn_listed_exported_and_undone(page, tmp_path: Path,
                                                          screenshots: Path):
    page.click("#tab-layout")
    page.click("#apply-preset")
    page.wait_for_selector('.well.blank[data-well="H1"]')
    page.click('#drag-mode [data-mode="select"]')
    assert page.get_attribute('#drag-mode [data-mode="select"]', "aria-pressed") == "true"
    page.click('#plate .well[data-well="A1"]')
    page.click('#plate .well[data-well="B2"]', modifiers=["Shift"])  # extends from A1
    assert sorted(page.eval_on_selector_all("#plate .well.selected",
                                            "ns => ns.map(n => n.dataset.well)")) == [
        "A1", "A2", "B1", "B2"]
    drag(page, "H1", "H2")  # selects only: the blanks stay blanks
    assert page.locator("#plate .well.selected").count() == 2
    assert plate_state(page)["H1"] == ("blank", "B")
    page.fill("#group-name", "NSB")
    page.click("#name-group")
    page.wait_for_selector('.well.grouped[data-well="H2"] .gname')
    assert page.text_content('.well[data-well="H1"] .gname') == "NSB"
    assert "NSB" in page.text_content("#group-list") and "H1 H2" in page.text_content("#group-list")
    page.click('.row-hdr[data-row="A"]')  # selects the row in this mode
    page.fill("#group-name", "B0")
    page.keyboard.press("Enter")
    page.wait_for_function("document.querySelectorAll('#plate .well.grouped').length === 14")
    page.screenshot(path=str(screenshots / "layout-groups.png"))
    with page.expect_download() as download_info:
        page.click("#export-layout")
    saved = tmp_path / "groups.csv"
    download_info.value.save_as(saved)
    layout = parse_layout_csv(saved.read_text(encoding="utf-8"))
    assert layout.groups()["NSB"] == ["H1", "H2"] and len(layout.groups()["B0"]) == 12
    page.focus("#plate")
    page.keyboard.press("Control+z")
    page.wait_for_function("document.querySelectorAll('#plate .well.grouped').length === 2")
    # Naming a well that holds nothing is refused with one line, nothing changes.
    page.click("#clear-layout")
    page.wait_for_function("document.querySelectorAll('#plate .well.grouped').length === 0")
    page.click('.col-hdr[data-col="5"]')
    page.fill("#group-name", "QC1")
    page.click("#name-group")
    page.wait_for_selector("#error-panel:not([hidden])")
    assert "hold nothing yet" in page.text_content("#error-message")


def test_a_finger_drag_assigns_the_wells_it_crosses(browser, live_server: str):
    context = browser.new_context(viewport={"width": 800, "height": 1000}, has_touch=True,
                                  is_mobile=False, bypass_csp=True)
    page = context.new_page()
    page.goto(live_server + "/")
    page.wait_for_selector("body[data-ready=true]")
    page.click("#tab-layout")
    page.click('#roles [data-role="sample"]')
    page.select_option("#replicates", "1")
    page.locator('.well[data-well="C4"]').scroll_into_view_if_needed()
    scrolled = page.evaluate("scrollY")
    start = page.locator('.well[data-well="B2"]').bounding_box()
    end = page.locator('.well[data-well="C4"]').bounding_box()
    cdp = context.new_cdp_session(page)

    def touch(kind: str, box: dict | None) -> None:
        points = [] if box is None else [{"x": box["x"] + box["width"] / 2,
                                          "y": box["y"] + box["height"] / 2}]
        cdp.send("Input.dispatchTouchEvent", {"type": kind, "touchPoints": points})

    touch("touchStart", start)
    for i in range(1, 6):  # the finger slides over the plate to C4
        touch("touchMove", {k: start[k] + (end[k] - start[k]) * i / 5 for k in start})
    touch("touchEnd", None)
    page.wait_for_function("document.querySelectorAll('#plate .well.sample').length === 6")
    assert sorted(plate_state(page)) == ["B2", "B3", "B4", "C2", "C3", "C4"]
    assert page.evaluate("scrollY") == scrolled  # the finger drew; the page did not scroll
    context.close()
