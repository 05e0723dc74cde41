"""How many cells a well gets is a count, not the name of what is added.

"Seed 5 x 10^4 cells per well in 100 µL", "50,000 HeLa cells", "2e4 cells": the count
before "cells" stayed in the liquid's name ("10^4 cells", or "50" where the thousands comma
cut the phrase).  :func:`without_cell_count` takes it off; the cells are the liquid.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_CELL_COUNT = lazy_re(
    r"^\s*(?:~\s*|approx\.?\s*|about\s+|ca\.?\s*)?(?:\d[\d.,]*(?:[ \u202f]\d{3})*\s*"
    r"(?:[x×*]\s*10\s*(?:\^|e|E)?\s*[-−]?\d+|[eE]\d+|\s*(?:k|thousand|million|mio)\b)?|"
    r"10\s*\^\s*\d+)\s*(?=(?!(?:[µu]l|ml|nl|of|per|x)\b)(?:[A-Za-z][\w-]*\s+){0,2}cells\b)", re.I)


def without_cell_count(text: str) -> str:
    """``text`` without a cell count at its start ("5 x 10^4 cells" -> "cells")."""
    return _CELL_COUNT.sub("", text, count=1)


__all__ = ["without_cell_count"]
