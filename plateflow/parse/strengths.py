"""The strength a text gives a reservoir liquid where it adds it: "capture antibody (2 µg/mL in
PBS)", "streptavidin-HRP (1:200)", "detection antibody diluted 1:1000 in blocking buffer",
"0.5 µg/mL detection antibody".  The user makes the liquid so before loading it; the reservoir
map and the bill of materials say it beside the name (the name alone left the user to find it
in the text again)."""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_AMOUNT = (r"\d[\d.,]*\s*(?:[pnµμumk]?g\s*/\s*[mµμu]?l|[pnµμum]?M(?![A-Za-z])|%|"
           r"(?:m?U|IU)\s*/\s*m?l)|\b1\s*:\s*\d[\d,.]*|\b\d+(?:[.,]\d+)?\s*[x×](?![A-Za-z])")
_STRENGTH = lazy_re(_AMOUNT, re.I)
_PARENTHESIS = lazy_re(r"\s*\(([^()]{1,60})\)")
_DILUTED = lazy_re(rf"\s*,?\s*(?:diluted|at|prepared\s+at|made\s+up\s+at)\s+((?:{_AMOUNT})"
                   r"[^,;.()]{0,40}?)(?=\s*(?:[,;.)]|\b(?:was|were|is|are|to|into|per)\b|$))",
                   re.I)
_BEFORE = lazy_re(rf"((?:{_AMOUNT}))\s+(?:of\s+)?$", re.I)


def stated_strength(name: str, text: str) -> str:
    """What ``text`` says ``name`` is made to, next to the name ("2 µg/mL in PBS"); ""."""
    if not name or not _STRENGTH.search(text):
        return ""  # (most sentences: no concentration at all)
    at = text.lower().find(name.lower())
    if at < 0:
        return ""
    rest = text[at + len(name):]
    for pattern in (_PARENTHESIS, _DILUTED):
        found = pattern.match(rest)
        if found and _STRENGTH.search(found.group(1)):
            return " ".join(found.group(1).split()).strip(" ,")
    before = _BEFORE.search(text, max(0, at - 24), at)
    return " ".join(before.group(1).split()) if before else ""
