"""A discussion that ends in the agreed list: only that list is the protocol.

A chat or a thread works a procedure out in turns: a first answer lists steps, a question
changes a volume, a reply scales the volumes down in prose, and the end gives "the agreed
steps" as a list.  Read whole, every draft became plate steps (three dispenses of the cell
suspension, two kinetic reads).  When a line announces the settled version (an adjective
and a noun of ``lexicon/final_versions.yaml``: "Here are the agreed steps:", "Revised
procedure (use this one):") and a list follows it, while an earlier list stands above it,
:func:`drafts_before_final_list` blanks the text from that earlier list's first item to the
announcement (same length, line breaks kept).  The lines above the first draft (the title,
the question that opened the thread) stay.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon
from plateflow.parse.list_marks import ITEM_LINE

_MIN_ITEMS = 2


@cache
def _patterns() -> tuple[re.Pattern[str], re.Pattern[str]]:
    data = lexicon("final_versions.yaml")
    adjectives = trie_alternation(map(str, data["adjectives"]))
    nouns = trie_alternation(map(str, data["nouns"]))
    lead = re_compile(rf"\b(?:{adjectives})\s+(?:[\w-]+\s+)?(?:of\s+(?:the\s+)?)?(?:{nouns})\b",
                      re.I)
    not_lead = re_compile(rf"\b(?:{trie_alternation(map(str, data['not_leads']))})\b", re.I)
    return lead, not_lead


def _items(lines: list[str], start: int, stop: int) -> list[int]:
    return [n for n in range(start, stop) if ITEM_LINE.match(lines[n])]


def _announcement(lines: list[str]) -> int | None:
    """The line that announces the settled list (the last such line), or None."""
    lead, not_lead = _patterns()
    for n in range(len(lines) - 1, 0, -1):
        line = lines[n]
        if not lead.search(line) or not_lead.search(line) or ITEM_LINE.match(line):
            continue
        after = next((m for m in range(n + 1, len(lines)) if lines[m].strip()), None)
        if after is not None and (line.rstrip().endswith(":") or ITEM_LINE.match(lines[after])):
            return n
    return None


def drafts_before_final_list(text: str) -> str:
    """``text`` with the drafts above an announced final list blanked."""
    lines = text.split("\n")
    n = _announcement(lines)
    if n is None or len(_items(lines, n + 1, min(len(lines), n + 40))) < _MIN_ITEMS:
        return text
    earlier = _items(lines, 0, n)
    if len(earlier) < _MIN_ITEMS:
        return text  # nothing above was a list of steps: the text has one version only
    first = earlier[0]
    for m in range(first, n + 1):
        lines[m] = " " * len(lines[m])
    return "\n".join(lines)


__all__ = ["drafts_before_final_list"]
