"""The unit a step table's column header carries ("VOL_UL", "Volume (µL)", "SHAKE_RPM").

A LIMS export or a spreadsheet names the unit once, in the header, and writes bare numbers
in the cells ("DISPENSE | INDUCTION BUFFER | 10"); the row's sentence needs "10 µL".  The
spellings are in ``lexicon/header_units.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_BARE = lazy_re(r"\s*\d+(?:[.,]\d+)?(?:\s*[-–]\s*\d+(?:[.,]\d+)?)?\s*")
"""A cell that is a number or a range of numbers and nothing else: it takes the unit."""


@cache
def _units() -> tuple[re.Pattern[str], dict[str, str]]:
    table = lexicon("header_units.yaml")
    spelled = {str(s).lower(): str(unit) for unit, spellings in table.items()
               for s in spellings}
    words = phrase_alternation(spelled)
    # the unit ends the header: "VOL_UL", "Volume (µL)", "time [min]", "µL" alone
    return re.compile(rf"(?:^|[_\s(\[/])(?P<unit>{words})\s*[)\]]?\s*$", re.I), spelled


def header_units(cells: list[str]) -> dict[int, str]:
    """Column index -> unit, for the header cells of ``cells`` that end in a unit."""
    pattern, spelled = _units()
    found: dict[int, str] = {}
    for index, cell in enumerate(cells):
        match = pattern.search(cell.strip())
        if match:
            found[index] = spelled[" ".join(match.group("unit").lower().split())]
    return found


def with_units(cells: list[str], units: dict[int, str] | None) -> list[str]:
    """``cells`` with each bare number given its column's unit ("10" -> "10 µL")."""
    if not units:
        return cells
    return [f"{cell.strip()} {units[index]}" if index in units and _BARE.fullmatch(cell)
            else cell for index, cell in enumerate(cells)]
