"""Counts that a reference to an earlier step restates rather than multiplies.

"Repeat the wash as in step 12 (4 washes of 300 uL)" after a step 12 that already says
"Repeat for a total of 4 washes" is step 12 once more: the bracket describes that wash, and
"4 washes" counts the washes of that step, not how many times to run it (four copies of a
4-wash step were 16 washes).  "Repeat steps 3-4 twice" / "repeat step 5 three times" still
run the steps again that many times.  The nouns of a count of washes are in
``lexicon/restated_counts.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes
from plateflow.parse.quantity_hits import Found


@cache
def _wash_noun() -> re.Pattern[str]:
    """The noun of a count of washes ("4 washes", "three wash cycles"), not of runs ("times")."""
    nouns = trie_alternation(lexicon("restated_counts.yaml")["wash_count_nouns"])
    return re.compile(rf"\b(?:{nouns})\b", re.I)


def in_brackets(text: str, start: int) -> bool:
    """Whether offset ``start`` of ``text`` lies inside a (...) or [...] aside (an open
    bracket before it that is not closed before it)."""
    depth = 0
    for char in text[:start]:
        if char in "([":
            depth += 1
        elif char in ")]" and depth:
            depth -= 1
    return depth > 0


def _rest_of_bracket(text: str, start: int) -> str:
    """The text from offset ``start`` to the end of the bracket it lies in."""
    close = min((i for i in (text.find(")", start), text.find("]", start)) if i >= 0),
                default=len(text))
    return text[start:close]


def restates(clause: str, hit: Found, names_a_wash: bool) -> bool:
    """Whether the repeat count ``hit`` of a "repeat step N ..." ``clause`` describes the
    named steps instead of multiplying them (``names_a_wash``: a wash is among them).  A
    count of washes ("4 washes") restates the wash; so does a bracketed count with the
    wash's volume ("(3 x 300 uL wash buffer)"), which describes it.  "Repeat steps 5-6
    (twice)" or "repeat step 3 three times" still runs them that often."""
    if not names_a_wash or hit.role != "plain":
        return False
    if _wash_noun().search(hit.text):
        return True
    return in_brackets(clause, hit.start) and bool(
        find_volumes(_rest_of_bracket(clause, hit.end)))
