"""Where the pieces of a sentence aim, as the clause splitter asks it: a later liquid aimed at
wells of its own ("..., 50 µL of diluent in each well"), a destination that names its wells
("to columns 1-10"), and a piece that says its own place ("... to the blank wells").

``plateflow.parse.clauses`` cuts a sentence at such a piece, and gives a liquid "followed by"
another the wells the first one named when the second names none.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_ROLE_WELLS = r"(?:blanks|standards|controls|NSBs?|backgrounds)\b"
"""A layout role's wells named by its plural alone ("in the blanks", "to the standards")."""
_LINES = r"rows?\s+[A-P]\b|columns?\s+\d|cols?\.?\s*\d"
NAMED_WELLS = lazy_re(
    r"\b(?:to|into|in)\s+(?:the\s+)?(?:[\w-]+\s+){0,3}?"
    rf"(?:wells?\s*\(?\s*(?:[A-P]\d|{_LINES})|{_LINES}|[A-P]\d{{1,2}}\b)", re.I)
"""A destination that names its wells ("to columns 1-10", "into wells B2-G11", "into the
reaction wells (columns 1-10)")."""
OWN_PLACE = lazy_re(r"\b(?:to|into|in)\s+(?:the\s+|each\s+|every\s+|all\s+)?(?:[\w-]+\s+){0,3}?"
                    r"(?:wells?|rows?|columns?|cols?|plates?)\b", re.I)
"""A piece that says where it goes ("... to the blank wells", "in each well")."""
_AIMED_NEXT = lazy_re(
    r"[^;.]{0,100}?\b(?:into|to|in)\s+(?:(?:the|each|every|all)\s+)?"
    r"(?:(?:wells?|of|odd|even|odd-numbered|even-numbered)\s+)*(?:rows?|columns?|cols?\.?|"
    r"wells?\b|[A-P]\d{1,2}\b|(?:[\w-]+\s+){1,2}?wells\b|" + _ROLE_WELLS + ")", re.I)
""" "...; 100 µL PBS into row H", "..., 50 µL of diluent in each well", "...; 10 µL buffer
in the blank wells" or "in the BLANKS": after a semicolon or a comma, a second liquid aimed
at its own wells ("..., 50 µL to columns 7-12": the same liquid, read_implicit gives it the
first one's name)."""


def aimed_next(masked: str, at: int) -> bool:
    """A liquid aimed at its own wells follows ``at`` (a bracketed aside, blank in ``masked``,
    counts as one space: "20 µL of X (or buffer for the controls) and 20 µL of Y in each well");
    the next 400 characters decide (linear in a long line)."""
    return _AIMED_NEXT.match(" ".join(masked[at:at + 400].split())) is not None
