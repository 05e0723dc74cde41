"""A text in a language the rules parser does not read is refused, not half read.

The rules parser reads English, German, French, Spanish, Italian, Portuguese, Dutch, Swedish,
Polish and Czech (``lexicon/languages_*.yaml``). A Norwegian, Danish or Slovak procedure shares
enough words (units, "minutter", "buffer", reagent names; Slovak "jamky", "inkubujte" with
Czech) with the read ones that parts of it would be read and the rest would become liquid
names, giving a run that looks plausible and is not the text.  So the text's words are counted
against the markers of the languages it does not read (``lexicon/unread_languages.yaml``) and
of those it does; where an unread language clearly leads, the parser stops with one line that
names it.
"""

from __future__ import annotations

from collections import Counter
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_WORD = lazy_re(r"[^\W\d_]+")
MIN_HITS = 5
"""Marker words needed before a text is called a language: a title or a name is not enough."""
LEAD = 1.5
"""The unread language must outnumber English and every read language by this factor."""


@cache
def _unread() -> dict[str, tuple[str, frozenset[str]]]:
    data = lexicon("unread_languages.yaml")
    return {code: (item["name"], frozenset(w.lower() for w in item["markers"]))
            for code, item in data.items()}


def unread_language(text: str, read_markers: dict[str, frozenset[str]],
                    min_hits: int = MIN_HITS,
                    counts: Counter[str] | None = None) -> tuple[str, list[str]]:
    """(language name, its words found) when the text is in a language not read, else ("", []).

    ``min_hits`` is lower where nothing else was read (a short text with no step at all)."""
    if counts is None:  # the parser passes the counts its language test made
        counts = Counter(_WORD.findall(text[:6000].lower()))
    read = max((sum(counts[w] for w in words) for words in read_markers.values()), default=0)
    for name, words in _unread().values():
        hits = sum(counts[w] for w in words)
        if hits >= min_hits and hits >= LEAD * max(read, 1):
            # ties by the word itself: ``words`` is a set, whose order changes from one
            # process to the next (the refusal named other words run to run)
            found = sorted((w for w in words if counts[w]), key=lambda w: (-counts[w], w))
            return name, found[:5]
    return "", []
