""""Read by tilting the plate", "read the titre by eye": a reading made by looking
(``lexicon/visual_reads.yaml``), no plate-reader measurement."""

from __future__ import annotations

import re
from functools import cache
from importlib import resources

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.quantities import find_wavelengths
from plateflow.yamlio import safe_load


@cache
def _looking() -> re.Pattern[str]:
    data = safe_load(resources.files("plateflow.parse").joinpath(
        "lexicon/visual_reads.yaml").read_text("utf-8"))
    words = trie_alternation(data["phrases"], gap=r"[\s-]+")
    return re_compile(rf"\b(?:{words})\b", re.I)


def reads_by_eye(clause: str) -> bool:
    """True when a read clause says the person looks at the wells ("by eye", "by tilting
    the plate", "under a microscope") and states no wavelength (which a reader would use)."""
    return not find_wavelengths(clause) and bool(_looking().search(clause))
