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


def first_bad_character(text: str) -> tuple[int, str] | None:
    """(0-based index, description) of the first character a name may not hold."""
    for index, ch in enumerate(text):
        category = unicodedata.category(ch)
        if category[0] == "C" or category in ("Zl", "Zp"):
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
