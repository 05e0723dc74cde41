"""A letter that quotes its methods: only the quoted passage is the protocol.

A reply to reviewers quotes the revised methods ('The Methods section now reads: "... 80 µL
of supernatant was mixed with ..."') and goes on about figures and other experiments ("We
also added a supplementary figure", "the inhibitor was added 30 min before LPS
stimulation"), which read as plate steps after the final read.  When the text outside its
quotes reads as such a letter (two markers or more of ``lexicon/quoted_methods.yaml``) and a
quoted passage of three lines or more states a volume, :func:`quoted_methods_only` blanks
everything but the quoted passages that state one (same length, line breaks kept).
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes

MIN_QUOTED_LINES = 3
"""A shorter quote is a phrase the letter discusses, not a passage of the methods."""
MIN_MARKERS = 2

_OPEN = lazy_re(r'[ \t]*["“]')
_CLOSE = lazy_re(r'["”][ \t]*$')


@cache
def _markers() -> re.Pattern[str]:
    words = lexicon("quoted_methods.yaml")["markers"]
    return re_compile(r"\b(?:" + "|".join(re.escape(w) for w in words) + r")\b", re.I)


def _passages(text: str) -> list[tuple[int, int]]:
    """(start, end) of each quoted passage: from a quote that opens a line to the first quote
    that closes a line, both quote marks included."""
    found: list[tuple[int, int]] = []
    start = None
    offset = 0
    for line in text.splitlines(keepends=True):
        body = line.rstrip("\r\n")
        stripped = body.strip()
        if start is None and _OPEN.match(body):
            start = offset + body.index(stripped[0])
            stripped = stripped[1:]  # (its own opening mark closes nothing)
        if start is not None and stripped and _CLOSE.search(stripped):
            found.append((start, offset + len(body.rstrip())))
            start = None
        offset += len(line)
    return found


def _blank(text: str) -> str:
    return re.sub(r"[^\n]", " ", text)


def quoted_methods_only(text: str) -> str:
    """``text`` with all but its quoted methods blanked, when it is a letter quoting them."""
    if '"' not in text and "“" not in text:
        return text
    passages = [(s, e) for s, e in _passages(text)
                if text.count("\n", s, e) + 1 >= MIN_QUOTED_LINES and find_volumes(text[s:e])]
    if not passages:
        return text
    bounds = zip([0] + [e for _, e in passages], [s for s, _ in passages] + [len(text)],
                 strict=True)
    outside = "".join(text[a:b] for a, b in bounds)
    if len({m.group(0).lower() for m in _markers().finditer(outside)}) < MIN_MARKERS:
        return text
    pieces, last = [], 0
    for start, end in passages:
        pieces += [_blank(text[last:start]), " ", text[start + 1:end - 1], " "]
        last = end
    return "".join(pieces + [_blank(text[last:])])
