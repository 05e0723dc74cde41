"""Wells the text keeps free of cells get no cells (check ``layout.cells_in_blank``).

"Wells containing medium without cells served as blanks", "blank: medium only, no cells",
"cell-free wells (background)": the assay's background is read in wells with no cells.  A
plan that seeds "the plate" puts cells in those wells too, and every value the blank
subtracts is wrong.  When the text says its blanks have no cells, a blank well of the layout
that receives a liquid named for cells is an error naming the wells.
"""

from __future__ import annotations

import re

from plateflow.assays.cell_liquids import NO_CELLS, is_cell_liquid
from plateflow.model.layout import PlateLayout, WellRole
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.simulate.result import SimulationResult
from plateflow.validate.findings import Finding, Location

CHECK = "layout.cells_in_blank"

_BLANK_WORDS = re_compile(r"\b(?:blanks?|background|no[\s-]cell\s+controls?)\b", re.I)


def _says_cell_free_blanks(text: str) -> bool:
    """A sentence of ``text`` names the blanks (or background wells) as holding no cells."""
    for sentence in re.split(r"(?<=[.;\n])\s+", text):
        if NO_CELLS.search(sentence) and _BLANK_WORDS.search(sentence):
            return True
    return False


def check_cell_free_wells(text: str, layout: PlateLayout,
                          simulation: SimulationResult | None) -> list[Finding]:
    """The finding of the module doc, or none."""
    if simulation is None or not simulation.ok or layout.is_default or \
            not _says_cell_free_blanks(text):
        return []
    seeded = []
    for well in layout.wells_with_role(WellRole.BLANK):
        ledger = simulation.wells.get(well)
        if ledger and any(e.kind == "add" and e.index >= 0 and is_cell_liquid(e.liquid)
                          for e in ledger.entries):
            seeded.append(well)
    if not seeded:
        return []
    return [Finding(
        criterion="completeness", check=CHECK, source="layout",
        location=Location(wells=seeded),
        message=f"{len(seeded)} blank well(s) receive cells, where the text says its blanks "
                "hold no cells",
        fix="seed only the wells that hold cells (e.g. 'seed 100 µL of cells into all wells "
            "except the blanks') and give the blanks medium alone, or mark the blank wells "
            "otherwise in the layout")]
