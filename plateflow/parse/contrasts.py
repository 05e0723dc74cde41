"""Two facts set against each other are two clauses: "the standards received 50 µL of buffer,
whereas the reaction was started in columns 3-12 by adding 50 µL of substrate".

A methods paragraph contrasts what two groups of wells got in one sentence.  "Whereas" opens
no condition (it never says when or if): both halves happened.  Read as a subordinate
clause, the half after it was no step, and the half before it took its words as far as the
sentence's end.  :func:`contrast_as_clauses` writes the contrast word after a comma as a
semicolon (``lexicon/contrasts.yaml``), so the clause reader reads each half on its own.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lexicons import lexicon


@cache
def _contrast() -> tuple[tuple[str, ...], re.Pattern[str]]:
    words = sorted(lexicon("contrasts.yaml")["contrast_words"], key=len, reverse=True)
    return tuple(words), re.compile(
        r"\s*[,;]\s*(?:" + "|".join(map(re.escape, words)) + r")\s+(?=[a-z])", re.I)


def contrast_as_clauses(sentence: str) -> str:
    """``sentence`` with ", whereas ..." written "; ..." (see the module)."""
    words, pattern = _contrast()
    low = sentence.lower()
    if not any(word in low for word in words):
        return sentence
    return pattern.sub("; ", sentence)
