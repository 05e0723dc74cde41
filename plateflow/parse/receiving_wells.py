"""Wells as the subject of an addition: "Rows A-D receive 100 µL of X; rows E-H get PBS".

A plate map told as a step names the wells first and lets them receive the liquid: "rows
A-D receive 100 µL of capture antibody", "the odd columns get 50 µL of antigen", "wells
B1-B6 are given 20 µL of standard", "H10-H12 get buffer".  :func:`wells_as_subject` writes
each such piece as the instruction it means ("Add 100 µL of capture antibody to rows A-D"),
so that the clause reader sees a verb, a liquid and its wells.

A pronoun subject after wells the sentence left out ("... to all wells except H10-H12; these
blanks receive 25 µL buffer", "except column 12; these get PBS") is those wells: the
liquid goes where the first one did not.  Without such wells before it the piece stays as
written.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.gate import gated
from plateflow.parse.group_targets import _table
from plateflow.parse.lazy import lazy_re
from plateflow.parse.wells import _WELL_ID

_RECEIVE = gated(
    r"(?:^|(?<=[;:])|(?<=\s[-–—]))\s*(?:(?:now|then|next|and|so)\b,?\s*)?(?P<dest>(?:(?:the|all|each|every)\s+)?(?:(?:odd|even)(?:[\s-]?numbered)?\s+)?"
    r"(?:wells?|rows?|columns?|cols?\.?)(?:\s[^.;:,]{0,50}?)?|"
    rf"{_WELL_ID}(?:\s*(?:-|–|,|and)\s*{_WELL_ID})*|(?P<pronoun>these|those|they)"
    r"(?:\s+[a-z]+){0,2}?)\s+(?:receive[sd]?|gets?|got|"
    r"(?:are|is|were|was)\s+given|(?:are|is|were|was)\s+filled\s+with)\s+"
    r"(?P<what>\d[\d.,]*\s*(?:[µμu]l|ml|nl|microlit\w*)\s+(?:of\s+)?"
    r"(?!(?:more|extra|again|each|per)\b)[A-Za-z][^.;]*)",
    ("receive", "get", "got", "given", "filled"), re.I)
"""A piece whose subject is wells, rows or columns and whose object is a volume of a liquid
(the piece may open with "now" or "then", or follow a dash: "Now column 1 - column 1 gets ...")
("get 50 µL more" names none, "are given 2 min to drain" is no volume: no addition is made
up for them)."""


@cache
def _left_out_pattern() -> re.Pattern[str]:
    words = sorted(_table()["except"], key=len, reverse=True)  # lexicon/groups.yaml
    return re.compile(r"\b(?:" + "|".join(r"\s+".join(map(re.escape, w.split())) for w in words)
                      + r")\s+(?:the\s+)?(?P<wells>[^;:,()]{1,40}?)\s*(?:\([^()]*\))?"
                      r"\s*[;:,]?\s*$", re.I)


def _left_out(before: str) -> str | None:
    """The wells the text before a pronoun left out ("all wells except H10-H12"), if any."""
    found = _left_out_pattern().search(before)
    if found is None or not _NAMES_WELLS.search(found.group("wells")):
        return None
    return found.group("wells").strip()


_NAMES_WELLS = lazy_re(rf"(?<![\w/]){_WELL_ID}\b|\b(?:wells?|rows?|columns?|cols?)\b", re.I)


def _rewrite(match: re.Match[str]) -> str:
    dest = match.group("dest").strip()
    if match.group("pronoun"):
        left_out = _left_out(match.string[:match.start()])
        if left_out is None:
            return match.group(0)  # "they get 50 µL ...": no wells the pronoun stands for
        dest = left_out
    return f"{' ' if match.start() else ''}Add {match.group('what').strip()} to {dest}"


def wells_as_subject(text: str) -> str:
    """``text`` with each "WELLS receive V of X" piece written "Add V of X to WELLS"."""
    if _RECEIVE.search(text) is None:
        return text
    return _RECEIVE.sub(_rewrite, text)


__all__ = ["wells_as_subject"]
