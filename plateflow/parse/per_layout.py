"""Dispenses whose liquid comes from the plate layout, said in words.

"Add 100 µL compound dilutions to B2-G11 per map", "pipette 5 µL of each standard and
lysate according to the plate map", "as laid out in the layout", "into the designated
wells": each well receives its own liquid from the layout (``DispenseStep.from_layout``),
never one reservoir trough for all of them.  The phrases are data
(``lexicon/per_layout.yaml``).
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon

_GAP = r"[\s-]+"  # words of a phrase stand apart by spaces or hyphens


@cache
def _patterns() -> tuple[re.Pattern[str], re.Pattern[str]]:
    data = lexicon("per_layout.yaml")
    lead, noun, alone, wells = (phrase_alternation(data[key], gap=_GAP)
                                for key in ("map_lead", "map_noun", "standalone", "wells"))
    by_map = re_compile(
        rf"(?<!\w)(?:(?:{lead})\s+(?:the\s+|our\s+|your\s+|this\s+)?(?:plate\s+)?(?:{noun})|"
        rf"{alone})(?!\w)", re.I)
    return by_map, re_compile(rf"(?<!\w)(?:{wells})(?!\w)", re.I)


def per_map(text: str) -> bool:
    """True when ``text`` says its liquids go where the plate map puts them."""
    return bool(_patterns()[0].search(text))


def per_designated_wells(text: str) -> bool:
    """True when ``text`` sends its liquid "into the designated wells"."""
    return bool(_patterns()[1].search(text))


def strip_per_map(text: str) -> str:
    """``text`` without its "per map" phrase (it names no liquid and no wells)."""
    return re.sub(r"\s{2,}", " ", _patterns()[0].sub(" ", text)).strip(" ,;")
