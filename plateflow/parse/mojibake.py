"""Text that went through the wrong code page, read as its author wrote it.

A UTF-8 file opened as Windows-1252 (or Latin-1) and saved again turns every non-ASCII
character into two or three: ``Âµl`` for µl, ``Â°C`` for °C, ``â€“`` for a dash, ``Ã—``
for ×.  The reader then finds no unit in "5 Âµl" and no temperature in "37 Â°C", so every
volume of such a paste was lost.  ftfy (the standard repair of this damage) undoes it; it is
asked only where such a sequence appears (a quick test first) and only to fix the encoding
(no other clean-up: quotes, widths and line breaks stay as written).
"""

from __future__ import annotations

from plateflow.parse.lazy import lazy_re

_MARKERS = lazy_re("[\u00c2\u00c3\u00e2][\u0080-\u00bf\u0152\u0153\u0160\u0161\u0178"
                   "\u017d\u017e\u0192\u02c6\u02dc\u2013-\u203a\u20ac\u2122]")
"""A lead byte of a two- or three-byte UTF-8 character (Â, Ã, â) read as Windows-1252,
followed by what a continuation byte reads as there: the sign of the damage."""


def repair_mojibake(text: str) -> str:
    """``text`` with UTF-8 read as Windows-1252 turned back into the characters meant."""
    if not _MARKERS.search(text):
        return text
    import ftfy  # only for a damaged text: most texts never load it

    return ftfy.fix_encoding(text)
