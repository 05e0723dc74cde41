"""Sequence words before a passive clause's subject are no part of the liquid's name."""

from __future__ import annotations

import re

from plateflow.parse.verbs import ADVERBS


def strip_leading_adverbs(text: str) -> str:
    """``text`` without the sequence words before a passive clause's subject ("Thereafter,
    10 µL of MTT ...", "Then 50 µL X", "Next, the conjugate"): no part of the liquid's name.
    A word of :data:`ADVERBS` goes only where a comma, a number or "the" follows it, so that
    "First antibody (100 µL) was added" keeps its name."""
    rest = text
    while True:
        found = re.match(r"^\s*(?P<w>[A-Za-z&]+)\s*(?P<c>,)?\s+(?P<next>\S)", rest)
        if found is None or found.group("w").lower() not in ADVERBS:
            return rest
        after = rest[found.start("next"):]
        if not (found.group("c") or after[:1].isdigit() or re.match(r"the\b", after, re.I)):
            return rest
        rest = after
