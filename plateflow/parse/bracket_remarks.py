"""Square brackets the text itself declares remarks: "[brackets] = deviation from the plan".

A run summary written afterwards keeps what was done outside brackets and what the SOP said,
and why it was changed, inside them ("10 ul per well [SOP: 20 ul; reduced so the fractions
would stretch]", "190 ul TMB into columns 1-7 [SOP: use the injector; injector was
blocked]").  Read as words, a bracket's volume competed with the step's, and its clauses
("injector was blocked") became steps of their own, since a remark that runs over a ";" or a
line break is no bracket pair for the clause reader to mask.  When a line of the text is a
legend for its brackets (``lexicon/bracket_remarks.yaml``), :func:`blank_declared_remarks`
turns every other bracketed passage into spaces (line breaks kept), so every offset and line
stays where it was.  A text without such a legend is unchanged: brackets elsewhere hold wells,
citations and amendments.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_BRACKETED = lazy_re(r"\[[^\[\]]{1,400}\]")


@cache
def _legend() -> tuple[tuple[str, ...], re.Pattern[str]]:
    data = lexicon("bracket_remarks.yaml")
    remark = "|".join(map(re.escape, sorted(data["remark_words"], key=len, reverse=True)))
    return tuple(data["bracket_words"]), re.compile(rf"\b(?:{remark})\b", re.I)


def _legend_line(text: str) -> tuple[int, int] | None:
    """The span of the first line that says what the brackets hold, or None."""
    words, remark = _legend()
    position = 0
    for line in text.split("\n"):
        low = line.lower()
        if any(word in low for word in words) and remark.search(line):
            return position, position + len(line)
        position += len(line) + 1
    return None


def _blank(match: re.Match[str]) -> str:
    return "".join(c if c == "\n" else " " for c in match.group(0))


def blank_declared_remarks(text: str) -> str:
    """``text`` with its bracketed remarks blanked when a legend declares them (see module)."""
    if "[" not in text or ("bracket" not in text.lower() and "[ ]" not in text):
        return text
    legend = _legend_line(text)
    if legend is None:
        return text
    start, end = legend
    return _BRACKETED.sub(_blank, text[:start]) + text[start:end] + \
        _BRACKETED.sub(_blank, text[end:])
