"""Two step verbs joined by a slash: "Aspirate/wash 4 times", "Cover/seal the plate".

Kit inserts write a compound step as verb/verb.  The reader knows each verb alone, but
"aspirate/wash" is no word of its own, so the wash went unread and only the emptying was
left.  Two verbs of different actions (``verbs.ACTIONS``) become "aspirate and wash"; two of
the same action ("flick/blot", "cover/seal") the first of them.  Anything else with a
slash ("µL/well", "standards/samples", "1:2/1:4") stays as it is.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.verbs import ACTIONS

_SLASHED = lazy_re(r"(?<![\w/])(?P<a>[A-Za-z]{2,})[ \t]*/[ \t]*(?P<b>[A-Za-z]{2,})(?![\w/])")


def _join(match: re.Match[str]) -> str:
    first, second = match.group("a"), match.group("b")
    one, two = ACTIONS.get(first.lower()), ACTIONS.get(second.lower())
    if one is None or two is None or first.lower() == second.lower():
        return match.group(0)
    return first if one == two else f"{first} and {second}"


def join_slashed_verbs(text: str) -> str:
    """``text`` with each verb/verb pair read as the two steps (or one) it names."""
    return _SLASHED.sub(_join, text) if "/" in text else text
