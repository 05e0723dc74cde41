"""Struck-out text: what the writer crossed out is no part of the protocol.

Lab notebooks and pasted documents keep corrections visible: "~~add 100 µL TMB~~ no, wash
first", "<del>37 °C</del> RT", "a̶d̶d̶ ̶T̶M̶B̶" (letters with the combining long stroke).
:func:`blank_struck` blanks the crossed-out part (same length: the offsets of the text stay
valid), so that it is neither a step nor part of a liquid's name.  A lone "~~" with no
partner on its line is left alone.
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
