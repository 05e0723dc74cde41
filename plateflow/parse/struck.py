"""Struck-out text: what the writer crossed out is no part of the protocol.

Lab notebooks and pasted documents keep corrections visible: "~~add 100 µL TMB~~ no, wash
first", "<del>37 °C</del> RT", "a̶d̶d̶ ̶T̶M̶B̶" (letters with the combining long stroke).
:func:`blank_struck` blanks the crossed-out part (same length: the offsets of the text stay
valid), so that it is neither a step nor part of a liquid's name; a strike that opens its
line leaves a bullet, so that the words after it are a record of their own.  A lone "~~"
with no partner on its line is left alone.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_TILDES = lazy_re(r"~~(?=\S)[^\n~]*?(?<=\S)~~")
"""Markdown strike-through, within a line: "~~add 100 ul TMB~~"."""
_TAGS = lazy_re(r"<(?P<tag>del|s|strike)\b[^>\n]*>[^<\n]*</(?P=tag)\s*>", re.I)
"""HTML strike-through: "<del>...</del>", "<s>...</s>", "<strike>...</strike>"."""
_STROKED = lazy_re(r"(?:[^\n]\u0336)+")
"""Characters each followed by U+0336 COMBINING LONG STROKE OVERLAY (a pasted strike)."""


def _spaces(match: re.Match[str]) -> str:
    """Spaces for the struck part; one that opens its line and has text after it leaves a
    bullet: what follows is a remark of its own ("~~add TMB~~ no, wash first"), not the
    tail of the line above."""
    text, start, end = match.string, match.start(), match.end()
    line_start = text.rfind("\n", 0, start) + 1
    line_end = text.find("\n", end)
    rest = text[end:] if line_end < 0 else text[end:line_end]
    if not text[line_start:start].strip() and rest.strip() and len(match.group(0)) >= 2:
        return "-" + " " * (len(match.group(0)) - 1)
    return " " * len(match.group(0))


def blank_struck(text: str) -> str:
    """``text`` with each crossed-out part blanked to spaces of the same length."""
    if "~~" in text:
        text = _TILDES.sub(_spaces, text)
    if "<" in text and re.search(r"<(?:del|s|strike)\b", text, re.I):
        text = _TAGS.sub(_spaces, text)
    if "\u0336" in text:
        text = _STROKED.sub(_spaces, text)
    return text
