"""Wells left out by name: "to every well except A1 and A2", "to columns 1-3 except H1-H3".

Read as wells, "except A1 and A2" named exactly the wells the text leaves out, so the liquid
went to those two wells only.  The words that leave wells out are the ones that leave groups
out ("except", "excluding", "other than" ...: ``lexicon/groups.yaml``).  A base that names
wells itself keeps those less the excluded ones; a base of "every well" becomes a selection
of the used wells less the named ones, which the compiler resolves against the layout.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.selection import WellSelection
from plateflow.parse.gate import folded
from plateflow.parse.group_targets import _table
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.wells import _WELL_ID, GRIDS, Grid, line_wells

_LONE_WELL = lazy_re(rf"\s*(?:(?:the\s+)?wells?\s+)?({_WELL_ID})(?![\w/])")
_FIRST_WORDS = ("except", "excluding", "other", "apart", "save", "not", "skip", "omit", "leav",
                "avoid")
"""The first words of the leaving-out words the split pattern reads (lower-case): a text with
none of them leaves no wells out."""


@cache
def _split_pattern() -> re.Pattern[str]:
    words = sorted((w for w in _table()["except"] if w not in {"but", "bar"}), key=len,
                   reverse=True)  # ("but", "bar": too common to split on alone)
    return re_compile(r"\b(?:" + "|".join(r"\s+".join(map(re.escape, w.split())) for w in words)
                      + r")\b", re.I)


def exclusion(where: str, grid: Grid = GRIDS[96]) -> tuple[list[str], list[str]] | None:
    """(the base's wells, the wells left out) when ``where`` leaves named wells out, else None.

    The base's wells are empty for "every well" (the whole used plate)."""
    low = folded(where)
    if low is not None:
        for word in _FIRST_WORDS:  # (a loop of "in": cheaper than any() of a generator)
            if word in low:
                break
        else:
            return None
    match = _split_pattern().search(where)
    if match is None:
        return None
    after = where[match.end():]
    left_out = line_wells(after, grid)
    lone = _LONE_WELL.match(after) if not left_out else None
    if lone and grid.holds(lone.group(1).upper()):
        left_out = [lone.group(1).upper()]  # "except A1": one well (alone, "H2" may be H2O)
    if not left_out:
        return None  # "except the NSB wells": a group, the group reader's
    return line_wells(where[:match.start()], grid), left_out


def aimed_wells(where: str, grid: Grid = GRIDS[96]) -> list[str] | WellSelection | None:
    """The target an exclusion gives: the base's wells less the left-out ones, or every used
    well less them (a selection); None when ``where`` leaves no named wells out."""
    found = exclusion(where, grid)
    if found is None:
        return None
    base, left_out = found
    if base:
        return [w for w in base if w not in left_out] or None
    phrase = re.sub(r"[.;]\s.*$|[.;]$", "", " ".join(where.split()))[:120]
    return WellSelection(exclude=left_out, phrase=phrase)
