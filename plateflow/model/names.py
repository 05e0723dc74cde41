"""Names as a protocol may carry them: one line of printable text.

A reagent name or a kit title travels from a parser (or a model's reply, or a
hand-edited ``structured.json``) into listings, the web review and generated robot
scripts.  A name that holds a line break, a control character or a Unicode line
separator is never a real liquid's name, and it is how text escapes its place in
those outputs, so the model refuses it here with a message that says where it is.
"""

from __future__ import annotations

import unicodedata
from typing import Annotated

from pydantic import AfterValidator

_LABELS = {"\n": "a line break", "\r": "a carriage return", "\t": "a tab",
           "\x00": "a NUL byte", "\u2028": "a Unicode line separator",
           "\u2029": "a Unicode paragraph separator", "\x85": "a next-line character"}


_REFUSED_CATEGORIES = frozenset({"Cc", "Cs", "Zl", "Zp"})
"""Controls, lone surrogates and the line/paragraph separators: each can end a line."""

_BIDI_CONTROLS = frozenset("\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069"
                           "\u200e\u200f\u061c")
"""Direction overrides, isolates and marks (LRM, RLM, ALM): they make text read
differently from what it holds.

Other format characters (a soft hyphen from a PDF, a zero-width joiner in an emoji) and
code points this Python does not know are left alone: they end no line, and the
emitter escapes or blanks them wherever a name lands in generated code."""


def first_bad_character(text: str) -> tuple[int, str] | None:
    """(0-based index, description) of the first character a name may not hold."""
    for index, ch in enumerate(text):
        category = unicodedata.category(ch)
        if category in _REFUSED_CATEGORIES or ch in _BIDI_CONTROLS:
            label = _LABELS.get(ch) or unicodedata.name(ch, "a control character").lower()
            return index, f"{label} (U+{ord(ch):04X})"
    return None


def check_one_line(text: str) -> str:
    """``text`` unchanged, or ValueError naming the character that a name may not hold."""
    bad = first_bad_character(text)
    if bad is not None:
        index, label = bad
        shown = text[:40].encode("unicode_escape").decode("ascii")
        raise ValueError(f"the name '{shown}' holds {label} at character {index + 1}: a name "
                         "must be one line of printable text (remove the line break or "
                         "control character)")
    return text


OneLine = Annotated[str, AfterValidator(check_one_line)]
"""A string that must be one line of printable characters (reagent names, kit titles)."""
