"""A series of plate lines written by its ends: "columns 2, 3, ... up to column 11", "rows
B, C ... H", "columns 2, 4, ... 12" (every other column).

Read comma by comma, such a series split its clause at each comma and named two or three
lines instead of all of them.  :func:`series_as_ranges` writes each as the range (or, for a
step of two or more, the list) it is, so that one clause names every line of it.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_ELLIPSIS_SERIES = lazy_re(
    r"(?i:\b(?P<kind>columns?|rows?|cols?\.?)\s+)(?P<a>\d{1,2}|[A-P]),\s*(?P<b>\d{1,2}|[A-P]),?\s*(?:\.{3}|…)\s*,?\s*"
    r"(?:(?:up\s+)?(?:to|through|till|until)\s+)?(?:(?:columns?|rows?)\s+)?"
    r"(?P<z>\d{1,2}|[A-P])\b")
"""A series written by its first two lines and its last: "columns 2, 3, ... up to column 11",
"rows B, C ... H" are the lines from the first to the last."""


def _series_as_range(match: re.Match[str]) -> str:
    a, b, z = match.group("a", "b", "z")
    if len({x.isdigit() for x in (a, b, z)}) != 1:
        return match.group(0)  # "2, 3, ... H": no one series
    value = int if a.isdigit() else ord
    first, step, last = value(a), value(b) - value(a), value(z)
    if step < 1 or last <= value(b) or (last - first) % step:
        return match.group(0)
    kind = match.group("kind")
    if step == 1:
        return f"{kind} {a}-{z}"
    series = range(first, last + 1, step)  # "columns 2, 4, ... 12": every other column
    return f"{kind} " + ", ".join(str(n) if a.isdigit() else chr(n) for n in series)


def series_as_ranges(text: str) -> str:
    """``text`` with each line series written by its ends ("columns 2, 3, ... 11") as the
    range it is ("columns 2-11"), so that no comma of it splits the clause."""
    if "..." not in text and "…" not in text:
        return text
    return _ELLIPSIS_SERIES.sub(_series_as_range, text)


__all__ = ["series_as_ranges"]
