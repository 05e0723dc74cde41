"""Wells as the subject of an addition: "Rows A-D receive 100 µL of X; rows E-H get PBS".

A plate map told as a step names the wells first and lets them receive the liquid: "rows
A-D receive 100 µL of capture antibody", "the odd columns get 50 µL of antigen", "wells
B1-B6 are given 20 µL of standard".  :func:`wells_as_subject` writes each such piece as the
instruction it means ("Add 100 µL of capture antibody to rows A-D"), so that the clause
reader sees a verb, a liquid and its wells.
"""

from __future__ import annotations

import re

from plateflow.parse.gate import gated

_RECEIVE = gated(
    r"(?:^|(?<=[;:])|(?<=\s[-–—]))\s*(?:(?:now|then|next|and|so)\b,?\s*)?(?P<dest>(?:(?:the|all|each|every)\s+)?(?:(?:odd|even)(?:[\s-]?numbered)?\s+)?"
    r"(?:wells?|rows?|columns?|cols?\.?)(?:\s[^.;:,]{0,50}?)?)\s+(?:receive[sd]?|gets?|got|"
    r"(?:are|is|were|was)\s+given|(?:are|is|were|was)\s+filled\s+with)\s+"
    r"(?P<what>\d[\d.,]*\s*(?:[µμu]l|ml|nl|microlit\w*)\s+(?:of\s+)?"
    r"(?!(?:more|extra|again|each|per)\b)[A-Za-z][^.;]*)",
    ("receive", "get", "got", "given", "filled"), re.I)
"""A piece whose subject is wells, rows or columns and whose object is a volume of a liquid
(the piece may open with "now" or "then", or follow a dash: "Now column 1 - column 1 gets ...")
("get 50 µL more" names none, "are given 2 min to drain" is no volume: no addition is made
up for them)."""


def wells_as_subject(text: str) -> str:
    """``text`` with each "WELLS receive V of X" piece written "Add V of X to WELLS"."""
    if _RECEIVE.search(text) is None:
        return text
    return _RECEIVE.sub(lambda m: f"{' ' if m.start() else ''}Add {m.group('what').strip()} "
                                  f"to {m.group('dest').strip()}", text)


__all__ = ["wells_as_subject"]
