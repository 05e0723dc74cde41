"""What a PDF page prints around the protocol: page numbers and a table of contents.

A manual pasted from a PDF keeps each page's footer ("Page 3 of 4", "- 3 -") and its table
of contents ("3  Plate procedure ........ 3").  A footer in the middle of a step joined
the step ("... in DMSO. Page 3 of 4"); an entry of the contents read as a step of its own
("Washing ..... 3" washed the plate before the procedure began).  The words are in
``lexicon/page_furniture.yaml``.

:func:`blank_page_furniture` blanks such a line together with the line break before it
(same length: the offsets of the text stay valid), so that a step cut by a page break reads
on as one block and no blank line is left where the footer stood.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.regex_cache import compile as re_compile  # kept on disk

_LEADER = r"(?:\.[ \t]?){4,}|…{2,}|_{4,}"
"""A dot leader between a title and its page number ("........", ". . . .", "……")."""


_ANY_LEADER = lazy_re(_LEADER)


@cache
def _furniture(leaders: bool) -> re.Pattern[str]:
    """The page furniture's lines; without ``leaders`` only the footers: the contents' entries
    and heading need a leader, and trying an entry at every line costs a scan of up to 90
    characters per line (2 % of a parse of a text with none)."""
    data = lexicon("page_furniture.yaml")
    page = trie_alternation(data["page"], gap=r"\s+")
    of = trie_alternation(data["of"], gap=r"\s+")
    contents = trie_alternation(data["contents"], gap=r"\s+")
    footer = rf"(?:{page})[ \t]*\d{{1,3}}(?:[ \t]*(?:{of})[ \t]*\d{{1,3}})?|-[ \t]*\d{{1,3}}[ \t]*-"
    entry = rf"[^\n]{{1,90}}?[ \t]*(?:{_LEADER})[ \t]*\d{{1,3}}"
    if not leaders:
        return re_compile(rf"(?m)^[ \t]*(?:{footer})[ \t]*$", re.I)
    return re_compile(
        rf"(?m)^[ \t]*(?:{footer}|{entry}|(?:{contents})[ \t]*:?(?=[ \t]*\n{entry}))[ \t]*$",
        re.I)


def blank_page_furniture(text: str) -> str:
    """``text`` with each page-number line and table-of-contents line (and the contents'
    heading) blanked to spaces, with the line break before it."""
    if not any(mark in text for mark in ("....", ". . . .", "……", "____")) and not re.search(
            r"(?im)^[ \t]*(?:\S+[ \t]*\d{1,3}\b|-[ \t]*\d)", text):
        return text  # (most texts: no leader, no line that opens with a word and a number)

    def blank(match: re.Match[str]) -> str:
        return " " * len(match.group(0))

    furniture = _furniture(_ANY_LEADER.search(text) is not None)
    spans = [m.span() for m in furniture.finditer(text)]
    if not spans:
        return text
    out = list(text)
    for start, end in spans:
        if start > 0 and text[start - 1] == "\n":
            start -= 1  # the line break before it goes too: the block around it reads on
        out[start:end] = " " * (end - start)
    return "".join(out)
