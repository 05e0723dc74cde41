""""Fill in the plate map", "fill out the run sheet": a "fill" whose object is paper or a file
(``lexicon/paper_forms.yaml``) is bench work, no liquid put into wells."""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes


@cache
def _form() -> re.Pattern[str]:
    data = lexicon("paper_forms.yaml")
    words = trie_alternation(data["objects"], gap=r"[\s-]+")
    return re_compile(
        rf"^\s*(?:in|out)?\s*(?:the\s+|a\s+|an\s+|your\s+|our\s+|their\s+|his\s+|her\s+)?"
        rf"(?:[\w-]+\s+){{0,2}}?(?:{words})\b", re.I)


def fills_a_form(obj: str) -> bool:
    """True when the object of a "fill" verb is a form, a map or a notebook ("in the plate
    map", "out the sample sheet") and no volume is stated (a volume fills wells)."""
    if find_volumes(obj):
        return False
    return bool(_form().match(obj))
