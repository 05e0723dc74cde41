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
from importlib import resources

from plateflow.parse.alternation import trie_alternation
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.yamlio import safe_load

_LEADER = r"(?:\.[ \t]?){4,}|…{2,}|_{4,}"
"""A dot leader between a title and its page number ("........", ". . . .", "……")."""


@cache
def _furniture() -> re.Pattern[str]:
    data = safe_load(resources.files("plateflow.parse").joinpath(
        "lexicon/page_furniture.yaml").read_text("utf-8"))
    page = trie_alternation(data["page"], gap=r"\s+")
    of = trie_alternation(data["of"], gap=r"\s+")
    contents = trie_alternation(data["contents"], gap=r"\s+")
    footer = rf"(?:{page})[ \t]*\d{{1,3}}(?:[ \t]*(?:{of})[ \t]*\d{{1,3}})?|-[ \t]*\d{{1,3}}[ \t]*-"
    entry = rf"[^\n]{{1,90}}?[ \t]*(?:{_LEADER})[ \t]*\d{{1,3}}"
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

    spans = [m.span() for m in _furniture().finditer(text)]
    if not spans:
        return text
    out = list(text)
    for start, end in spans:
        if start > 0 and text[start - 1] == "\n":
            start -= 1  # the line break before it goes too: the block around it reads on
        out[start:end] = " " * (end - start)
    return "".join(out)
