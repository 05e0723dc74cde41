"""A section heading that names the assay plate: the steps under it happen in its wells.

A kit's quick card, a poster box or a bench sheet heads its plate part with the plate and
nothing else: "ASSAY (white 384 low-vol)", "On the plate - black 96-well", "Assay plate:".
The items under it are terse ("16 µL lysate", "+ 4 µL mix", "4 h RT") and name no wells, so
that, read alone, an addition with no destination is tube work. :func:`plate_heading` puts
the plate in context when the reader enters such a section, as a sentence naming the plate
would ("In a white 384-well plate, add ..."). A heading names the plate with a plate word
(``PLATE_RE``) or a plate format: a well count and a format word ("384 LV", "96-w",
"384 low-vol", "half-area 96"). A heading with a preparation plate's role word ("Cells (96
plate)", "Dilution plate") names another plate, and one outside plate work (preparation,
notes: ``section_kind``) none.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.read_patterns import PLATE_RE

_FORMAT = lazy_re(r"(?<![\d.,])(?:6|12|24|48|96|384|1536)[\s-]*(?:w|wp|lv|sv|low[\s-]*vol(?:ume)?"
                  r"|small[\s-]*vol(?:ume)?|half[\s-]*area|(?:1/2|½)[\s-]*area)\b"
                  r"|\b(?:half|1/2|½)[\s-]*area[\s-]*(?:96|384)\b", re.I)
"""A plate's format without the word plate: "384 LV", "96-w", "384 low-vol", "half-area 96"."""
_WORD = lazy_re(r"[a-z][\w-]*", re.I)


@cache
def _preparation_words() -> frozenset[str]:
    """The role words of a preparation plate (``lexicon/plates.yaml``), single words."""
    data = lexicon("plates.yaml")
    return frozenset(str(w).lower() for w in data["preparation"] if " " not in str(w))


def names_assay_plate(heading: str) -> bool:
    """True when ``heading`` names a plate (a plate word or a format) and no preparation
    plate's role word."""
    if not (PLATE_RE.search(heading) or _FORMAT.search(heading)):
        return False
    return not any(w.lower() in _preparation_words() for w in _WORD.findall(heading))


def plate_heading(ctx: ParseContext, heading: str, section: str, seen: str | None) -> str:
    """On entering the section ``heading`` (``seen``: the heading of the sentence before),
    put the plate in ``ctx``'s context when the heading names the assay plate; returns
    ``heading``, the next call's ``seen``."""
    if heading != seen and heading and section == "normal" and names_assay_plate(heading):
        ctx.plate_mentioned, ctx.tube_context = True, False
    return heading


__all__ = ["names_assay_plate", "plate_heading"]
