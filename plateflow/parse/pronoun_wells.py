""""Skip the edge wells for cells - just put 100 µL medium in them": a destination said by a
pronoun ("in them", "into those") is the wells the sentence named before it, unless tubes
were named there (then the liquid goes into the tubes: bench work)."""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.read_patterns import _TUBE_RE, PLATE_RE

_INTO_THEM = lazy_re(r"\bin(?:to)?\s+(?:them|those|these)\b", re.I)


def into_named_wells(sentence: str, clause: str) -> bool:
    """True when ``clause`` (of ``sentence``) puts liquid "in them" and the sentence named
    wells or the plate before the pronoun, and no tubes."""
    them = _INTO_THEM.search(clause)
    if them is None:
        return False
    at = sentence.lower().find(clause.lower())
    before = sentence[:max(at, 0)] + clause[:them.start()]
    return bool(PLATE_RE.search(before)) and not _TUBE_RE.search(before)
