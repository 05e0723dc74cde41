"""What a liquid's name says of cells: one reading for the compiler and the validator.

"HepG2 cells", "cell suspension" are cells (seeded by the run, they settle on the wells'
bottom); "cell lysate", "cell-free medium", "complete medium without cells" are not.
"""

from __future__ import annotations

import re

from plateflow.regex_cache import compile as re_compile  # kept on disk

NO_CELLS = re_compile(
    r"\b(?:without|no|free\s+of|lacking)\s+(?:\w+\s+)?cells?\b|\bcell[\s-]?free\b|"
    r"\bno[\s-]cells?\b", re.I)
"""Words that say a liquid or a well holds no cells ("medium without cells", "cell-free")."""
_CELLS = re_compile(
    r"\bcells?\b(?![\s-]*(?:free|lysates?|lysis|extracts?|debris))|\bcell\s+suspension\b|"
    r"^\s*suspension\b", re.I)


def is_cell_liquid(name: str) -> bool:
    """True when the liquid ``name`` is cells (module doc)."""
    return bool(_CELLS.search(name)) and not NO_CELLS.search(name)
