""""Read by tilting the plate", "read the titre by eye": a reading made by looking
(``lexicon/visual_reads.yaml``), no plate-reader measurement."""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_wavelengths


@cache
def _looking() -> re.Pattern[str]:
    data = lexicon("visual_reads.yaml")
    words = trie_alternation(data["phrases"], gap=r"[\s-]+")
    return re_compile(rf"\b(?:{words})\b", re.I)


def reads_by_eye(clause: str) -> bool:
    """True when a read clause says the person looks at the wells ("by eye", "by tilting
    the plate", "under a microscope") and states no wavelength (which a reader would use)."""
    return not find_wavelengths(clause) and bool(_looking().search(clause))
