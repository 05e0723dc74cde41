"""Where a liquid's name ends at a comma: a list of liquids stays whole, a tail is cut.

"standards, controls and samples" and "calibrators, positive and negative controls and
diluted samples" name the liquids of one addition; "X, diluted in Y" and "Wash Buffer,
aspirate, tap dry" name one liquid and then say something else about it.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_VERB_ITEM = lazy_re(
    r"^(?:then\s+)?(?:aspirate|tap|blot|flick|decant|discard|remove|empty|invert|repeat|incubate|"
    r"wash|rinse|mix|shake|add|cover|seal|read|wait|dry|pat|drain|dump|leave)\b", re.I)


_LEAD_ADJECTIVE = lazy_re(
    r"[A-Za-z-]+(?:ed|ated|al|ive|ous|ic|-free)|warm|fresh|cold|ice-cold|sterile", re.I)
"""An adjective the liquid's own noun follows after a comma ("warm, fresh medium")."""


_PLACE = lazy_re(r"\b(?:columns?|rows?|wells?)\b", re.I)
"""A part that says where ("Samples, columns 3-12, duplicates"): no liquid of the list."""


def list_or_cut(text: str) -> str:
    """Keep "standard, control, and sample" whole; cut "X, diluted in Y" at the comma."""
    if "," not in text:
        return text
    parts = [p.strip() for p in text.split(",")]
    for index, part in enumerate(parts[1:], start=1):
        if _VERB_ITEM.match(part):
            # "Wash Buffer, aspirate, tap dry": the list of actions is not part of the name
            return ", ".join(parts[:index]) if index > 1 else parts[0]

    def words(part: str) -> int:
        return len([w for w in part.split() if w.lower() not in {"the", "a", "an", "each", "all"}])

    def short(part: str) -> bool:  # (a last item may join more: "positive and negative
        return words(part) <= 5 or all(  # controls and diluted samples")
            words(q) <= 3 for q in re.split(r"\s+(?:and|or|&)\s+", part))

    listy = all(short(p) and not re.match(r"[~≈]?\d", p) and not _PLACE.search(p)
                and not re.search(r"\d\s*(?:h|hr|min|s|rpm|°)\b|\bRT\b|\b(?:hours?|minutes?|"
                                  r"overnight|room\s+temp\w*|washes|again)\b", p, re.I)
                for p in parts if p) and (
        re.search(r"\s(?:and|or|&)\s|/", text + " ") or len([p for p in parts if p]) >= 3)
    if listy:
        return text
    if len(parts) >= 2 and _LEAD_ADJECTIVE.fullmatch(parts[0]) and words(parts[1]) <= 5:
        # "biotinylated, affinity-purified rabbit IgG", "serum-free, glucose-free DMEM"
        return f"{parts[0]}, {parts[1]}"
    return parts[0]


__all__ = ["list_or_cut"]
