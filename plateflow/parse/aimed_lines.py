"""A line that sends a volume to its wells starts a step of its own.

"- start: 100 µL ALP -> A1-C10, fast" / "   100 µL buffer -> A11-C12 instead of enzyme": the
second line is indented under the first list item, as a wrapped line would be, but it is the
next step.  Where the line above sends its own volume to wells too, the two are two steps.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_AIMED_VOLUME = lazy_re(
    r"(?:^\s*|\b)\d+(?:[.,]\d+)?\s*(?:[µμu][lL]|m[lL])\b(?:[^.;:]|(?<=\d)\.(?=\d)){0,50}?"
    r"(?:->|→|=>|\binto\b)\s*"
    r"(?:(?:the\s+)?(?:wells?|rows?|cols?\.?|columns?)\s+)?[A-P]?\d", re.I)
"""A volume sent to its wells by an arrow or "into" ("100 µL buffer -> A11-C12", "50 µL PBS into
column 12"): a line that opens with one is a step of its own when the line above sends its
own volume so, not the wrapped end of that line's sentence."""


def starts_own_step(previous: str, current: str) -> bool:
    """``current`` sends a volume to its wells (``_AIMED_VOLUME``) and so does the line above:
    a step of its own, also as an indented line under a list item."""
    return bool(_AIMED_VOLUME.match(current)) and bool(_AIMED_VOLUME.search(previous))
