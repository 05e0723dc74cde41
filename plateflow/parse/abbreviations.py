"""Names cut short in table labels ("Endotox (µl)" in a text about endotoxin).

A table's first column often abbreviates a liquid the prose names in full. A label word
that the text uses nowhere else, and that opens one word the text uses, is that word.
"""

from __future__ import annotations

import re
from collections import Counter

MIN_PREFIX = 4
"""Shorter cuts ("Std", "Buf") are too ambiguous to expand from the text alone."""
DOMINANT = 2 / 3
"""The full word must account for this share of the words the cut could open."""


def expand_abbreviation(phrase: str, words: Counter[str]) -> str:
    """``phrase`` with each cut-short word written out as the text writes it elsewhere."""
    def expand(match: re.Match) -> str:
        cut = match.group(0)
        low = cut.lower()
        if len(low) < MIN_PREFIX or words.get(low, 0) > 1:
            return cut  # a word of its own in this text
        candidates = {w: n for w, n in words.items() if w.startswith(low) and len(w) > len(low)}
        if not candidates:
            return cut
        best, count = max(candidates.items(), key=lambda item: item[1])
        if count < 2 or count < DOMINANT * sum(candidates.values()):
            return cut
        return best[:1].upper() + best[1:] if cut[:1].isupper() else best

    return re.sub(r"[A-Za-z]+", expand, phrase)
