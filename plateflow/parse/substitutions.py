"""A substitution in an exclusion: "to every well except the NSB wells, which get 25 µL assay
buffer instead" is two additions: the reagent to every well but the NSB wells, and the
assay buffer to the NSB wells.  Without this the exclusion was kept and the substitute
dropped, so those wells ended with less volume than the rest.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_GETS = r"(?:get|gets|receive|receives|take|takes|are\s+given|is\s+given|have|has)"
_SUBSTITUTES = lazy_re(
    rf"^(?P<head>.*?\bexcept\s+(?:for\s+)?(?:in\s+)?(?P<group>(?:the\s+)?[^,;()]+?))\s*"
    rf"(?:,\s*which|;\s*(?:the\s+)?(?P=group)|\(\s*(?:which|they)|,\s*(?:where|and)\s+"
    rf"(?:the\s+)?(?P=group))\s+{_GETS}\s+(?P<what>\d[^.;()]*?)\s+instead\b\s*\)?"
    rf"(?P<tail>.*)$", re.I)
"""The sentence's head (the addition and its exclusion), the excluded group, what that
group gets instead, and the rest of the sentence."""


def substitution_pieces(text: str) -> list[str] | None:
    """The two additions a substitution in an exclusion says, or None when it says none."""
    if "instead" not in text.lower() or "except" not in text.lower():
        return None
    match = _SUBSTITUTES.match(text)
    if match is None:
        return None
    group = re.sub(r"^the\s+", "", match.group("group").strip(), flags=re.I)
    tail = match.group("tail").strip(" ,")
    first = match.group("head").rstrip(" ,") + (f", {tail}" if tail and tail != "." else "")
    return [first.rstrip(".") + ".", f"Add {match.group('what').strip()} to the {group}."]
