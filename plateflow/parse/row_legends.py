"""Legends of rows inside a column target: "to columns 3 and 4 (row A: liver, row B: muscle)".

The rows the legend names are the rows of those columns that get the liquid; the legend's text
is blanked so that its "row A" is not read as a line of its own.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_LEGEND_ENTRY = lazy_re(r"\brows?\s+(?P<r>[A-P])\s*[:=]", re.I)
"""One entry of a legend of rows: "row A: liver", "row H = blank"."""
_LEGEND = lazy_re(r"\((?=\s*rows?\s+[A-P]\s*[:=])[^()]*\)", re.I)
"""A bracket that opens with a legend entry: what each row of the named columns holds."""


def row_legend(text: str) -> tuple[list[str], str] | None:
    """The rows a bracketed legend names ("(row A: liver, row B: muscle)"; "row A = 2000
    ... row H = blank" is rows A to H) and ``text`` with the legend blanked, or None."""
    legend = _LEGEND.search(text)
    if legend is None:
        return None
    rows: list[str] = []
    previous_end = None
    for entry in _LEGEND_ENTRY.finditer(legend.group(0)):
        row = entry.group("r").upper()
        gap = legend.group(0)[previous_end:entry.start()] if previous_end is not None else ""
        if rows and ("..." in gap or "…" in gap) and row > rows[-1]:
            rows += [chr(r) for r in range(ord(rows[-1]) + 1, ord(row))]  # "A ... H": a range
        rows.append(row)
        previous_end = entry.end()
    if len(rows) < 2:
        return None
    blanked = text[:legend.start()] + " " * len(legend.group(0)) + text[legend.end():]
    return rows, blanked
