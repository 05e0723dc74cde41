"""Work in a cell-culture plate is bench work: "add 200 µL lysis buffer per well of the
24-well culture plate", "seed 500 µL into each well of a 12-well plate".

plateflow runs 96-, 384- and 1536-well assay plates; a 6-, 12-, 24- or 48-well plate
(``culture_formats`` in ``lexicon/plates.yaml``) is where cells grow before the assay.
A dispense into one was read as a dispense into the assay plate.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lexicons import lexicon


@cache
def _pattern() -> re.Pattern[str]:
    formats = "|".join(str(n) for n in sorted(lexicon("plates.yaml")["culture_formats"],
                                                  reverse=True))
    return re.compile(rf"(?<![\d.])(?:{formats})[- ]?wells?\s+(?:[\w-]+\s+){{0,2}}?"
                      r"(?:plates?|dish(?:es)?)\b", re.I)


def names_culture_plate(text: str) -> bool:
    """True when ``text`` names a culture plate format ("the 24-well culture plate")."""
    return "well" in text.lower() and bool(_pattern().search(text))
