"""A step's conditions are never part of its liquid's name.

Terse notes put the conditions of a step next to its liquid with no preposition between:
"blk 1h RT 200ul 1%BSA/PBS", "coat o/n 4C 100ul", "conj 100 µl 30' 37C".  Durations,
temperatures, "RT", "o/n", "dark" or "on the shaker" at the start or end of a reagent
phrase are the step's wait, not words of the name (:func:`strip_conditions`).
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_durations, find_temperatures

_WORDS = (r"o/n|overnight|(?:in\s+(?:the\s+)?)?dark|on\s+ice|(?:on\s+(?:a\s+|the\s+)?)?shaker|"
          r"shaking|at|for|@|~|ca\.|approx\.?|about|[,;+]")
_LEADING_WORD = lazy_re(rf"\s*(?:{_WORDS})(?![\w/])\s*", re.I)
_TRAILING_WORD = lazy_re(rf"(?<![\w/])(?:{_WORDS})\s*!*$", re.I)


_UNIT = (r"(?:h|hrs?|hours?|min\w*|s|secs?|seconds?|days?|'|′|°\s*[cf]?|º\s*c?|c|k)(?![a-z])")
_CONDITION = (r"(?:(?:~|≈|ca\.|approx\.?|about|around)\s*)?"
              rf"(?:\d[\d.,]*\s*(?:-\s*\d[\d.,]*\s*)?{_UNIT}|"
              rf"(?<![a-z])(?:an?|one|two|three|four|five|half|twenty|thirty|forty|fifty|sixty)"
              rf"\s+{_UNIT}|(?<![a-z])(?:o/n|overnight|rt|r\.t\.?|room\s+temp\w*|ambient)"
              r"(?![a-z]))")
_OPENS = lazy_re(rf"^\s*{_CONDITION}", re.I)
_CLOSES = lazy_re(rf"{_CONDITION}\s*[!.,;]*\s*$", re.I)
"""A duration or temperature opening or closing the phrase - a cheap necessary condition for
:func:`strip_conditions`, which reads the durations and temperatures only then."""


def _might_hold(text: str) -> bool:
    # the closing test looks at the last 40 characters only: a search for an end-anchored
    # pattern tries every place of the text, and no condition is longer
    return bool(_OPENS.match(text) or _CLOSES.search(text, max(0, len(text) - 40)))


def strip_conditions(text: str) -> str:
    """``text`` without the durations, temperatures and condition words that open or close
    it ("1h RT 1%BSA/PBS" -> "1%BSA/PBS", "o/n 4C" -> "")."""
    if not text or not _might_hold(text):
        return text
    hits = [(h.start, h.end) for h in find_durations(text) + find_temperatures(text)]
    if not hits:
        return text
    starts = {s: e for s, e in hits}
    ends = {e: s for s, e in hits}
    pos, stripped = 0, False
    while pos < len(text):
        while pos < len(text) and text[pos].isspace():
            pos += 1
        if pos in starts:
            pos, stripped = starts[pos], True
            continue
        word = _LEADING_WORD.match(text, pos)
        if word and word.end() > pos and stripped:
            pos = word.end()
            continue
        break
    if not stripped:
        pos = 0
    end, cut = len(text), False
    while end > pos:
        while end > pos and text[end - 1] in " \t!.,;":
            end -= 1
        if end in ends and ends[end] >= pos:
            end, cut = ends[end], True
            continue
        word = _TRAILING_WORD.search(text, pos, end)
        if word and cut and word.start() < end:
            end = word.start()
            continue
        break
    if not cut:
        end = len(text)
    return text[pos:end].strip(" ,;") if (stripped or cut) else text
