"""A lead time that opens a terse line: "45 min before harvest: 10 uL lysis buffer into
E2-G2, 37 C, 45 min" says WHEN the line is done, not that it describes something.

The verbless-clause reader (:mod:`plateflow.parse.read_implicit`) takes a "before" for
descriptive text ("stable for 2 days before use"); a fronted "N min before X:" / "prior to
harvest," is the time the addition is made, and the line after it is read as written (it was
dropped, and the max-release wells of an LDH assay got no lysis buffer).  The words are in
``lexicon/fronted_places.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lexicons import lexicon

_TIME = r"\d+(?:[.,]\d+)?\s*(?:min(?:utes?|s)?|h(?:ours?|rs?)?|s(?:ec(?:onds?|s)?)?|days?)"


@cache
def _lead_time() -> tuple[re.Pattern[str], tuple[str, ...]]:
    """(a fronted lead time and its colon or comma: "45 min before harvest: ", "1 h prior to
    the spin, ", "Before harvest: "; the first words of its lead words).  One to four words
    name the event, with no number, so "before 100 µL ..." is never one."""
    data = lexicon("fronted_places.yaml")
    leads = trie_alternation(data["lead_words"])
    approx = trie_alternation(data["lead_approximations"])
    pattern = re.compile(
        rf"^\W*(?:(?:{approx})\s*)?(?:{_TIME}\s+)?(?:{leads})\s+(?:the\s+)?"
        r"(?:[A-Za-z][A-Za-z-]*\s*){1,4}[:;,]\s+(?=\S)", re.I)
    return pattern, tuple(sorted({w.split()[0] for w in data["lead_words"]}))


def without_lead_time(clause: str) -> str:
    """``clause`` without a fronted lead time ("45 min before harvest: 10 uL X into E2-G2"
    -> "10 uL X into E2-G2"), or ``clause`` itself when it opens with none."""
    pattern, first_words = _lead_time()
    low = clause[:40].lower()
    if not any(word in low for word in first_words):
        return clause  # (most clauses: string tests, no pattern)
    found = pattern.match(clause)
    return clause[found.end():] if found else clause
