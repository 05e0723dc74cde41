"""Blanks the text keeps free of cells get no cells (check layout.cells_in_blank)."""

from __future__ import annotations

import pytest

from plateflow.loop import translate
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole

_END = ("Incubate overnight at 37 °C. Add 10 µL MTT to each well. Incubate 3 h at 37 °C. "
        "Read at 570 nm.\n")


def _layout() -> PlateLayout:
    wells = [WellAssignment(well=f"{r}1", role=WellRole.BLANK) for r in "ABC"]
    wells += [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample=f"drug {c}")
              for r in "ABC" for c in range(2, 5)]
    return PlateLayout(wells=wells, name="viability")


def _checks(text: str) -> set[str]:
    record = translate("MTT viability\n" + text, _layout())
    return {f.check for f in (record.final.findings if record.final else [])}


@pytest.mark.parametrize("said", [
    "Wells containing medium without cells served as blanks.",
    "Blank wells: medium only, no cells.",
    "Column 1 is the cell-free background (blank).",
])
def test_cells_seeded_into_cell_free_blanks_are_an_error(said: str) -> None:
    checks = _checks(f"{said} Seed 100 µL of cells into each well. " + _END)
    assert "layout.cells_in_blank" in checks


@pytest.mark.parametrize("text", [
    "Wells containing medium without cells served as blanks. Seed 100 µL of cells into all "
    "wells except the blanks. Add 100 µL of medium to the blank wells. ",
    "Seed 100 µL of cells into each well. ",  # the text says nothing of cell-free blanks
])
def test_seeding_that_spares_the_blanks_or_a_text_silent_on_them_is_no_error(text: str):
    assert "layout.cells_in_blank" not in _checks(text + _END)


def test_medium_without_cells_into_the_blanks_is_no_error() -> None:
    text = ("Column 1: medium without cells (background, blank). Seed 100 µL of cells into "
            "wells A2-C4. Pipette 100 µL of complete medium without cells into wells A1-C1. ")
    assert "layout.cells_in_blank" not in _checks(text + _END)
