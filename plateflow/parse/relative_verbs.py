"""Whether a stretch of a sentence holds a relative clause with a verb ("that lyses"), asked
at each separator of the sentence without reading the sentence from its start each time.

The clause splitter asks, at each "and" or ";" it might cut at, whether the clause so far
holds "that/which/who" + a verb in its -s form ("a reagent that lyses the cells and blocks
X" is one relative clause).  A search of every stretch from the last cut read the text
before the separator again at each separator: quadratic on a long sentence that is never
cut (50 kB of ";wells" lines took seconds).  Every match starts at "that", "which" or "who"
(in any case, as ``re.IGNORECASE`` folds them) where no word character is before it - or at
the stretch's first character, which the stretch's search treats as the start of the text -
so :meth:`RelativeVerbs.between` searches from the first such place in the stretch: the same
answer as a search of the whole stretch, reading only from that place on.
"""

from __future__ import annotations

import re
from bisect import bisect_left

from plateflow.parse.lazy import lazy_re

RELATIVE_VERB = lazy_re(r"\b(?:that|which|who)\s+(?:\w+ly\s+)?[a-z]+s\b", re.I)
"""A relative clause with a verb in its -s form: what follows 'and' with one continues it."""
_RELATIVE_WORD = lazy_re(r"t(?=hat)|w(?=hich|ho)", re.I)
"""Each place a relative word starts: one character taken, the rest looked at, so that
overlapping words are found too ("thathat"), and a search skips to a "t" or a "w"."""


class RelativeVerbs:
    """:data:`RELATIVE_VERB` searched in stretches of one text."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.starts: list[int] | None = None  # found at the first question (most never ask)
        self.free: list[int] = []

    def _places(self) -> list[int]:
        if self.starts is None:
            text = self.text
            self.starts = [m.start() for m in _RELATIVE_WORD.finditer(text)]
            # where "\b" holds before the word in the whole text (no word character before it)
            self.free = [p for p in self.starts if p == 0 or not _is_word(text[p - 1])]
        return self.starts

    def between(self, begin: int, end: int) -> bool:
        """Whether ``RELATIVE_VERB.search(text[begin:end])`` finds a match."""
        starts = self._places()
        first = self.free[index] if (index := bisect_left(self.free, begin)) < len(
            self.free) else end
        at = bisect_left(starts, begin)
        if at < len(starts) and starts[at] == begin:
            first = begin  # the stretch's first character: "\b" holds there in the stretch
        if first >= end:
            return False
        return RELATIVE_VERB.search(self.text[first:end]) is not None


def _is_word(char: str) -> bool:
    """A character ``\\w`` matches (``re``'s word test: alphanumeric or the underscore)."""
    return char.isalnum() or char == "_"


__all__ = ["RELATIVE_VERB", "RelativeVerbs"]
