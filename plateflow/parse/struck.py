"""Struck-out text: what the writer crossed out is no part of the protocol.

Lab notebooks and pasted documents keep corrections visible: "~~add 100 µL TMB~~ no, wash
first", "<del>37 °C</del> RT", "a̶d̶d̶ ̶T̶M̶B̶" (letters with the combining long stroke).
:func:`blank_struck` blanks the crossed-out part (same length: the offsets of the text stay
valid), so that it is neither a step nor part of a liquid's name; a strike that opens its
line leaves a bullet, so that the words after it are a record of their own.  A lone "~~"
with no partner on its line is left alone.

A pasted document's tracked changes (:func:`current_version`) read as the version they lead
to: "[deleted: 100 µl] 50 µl" is 50 µl, "fresh[inserted: , enough for all wells]" keeps the
inserted words, a "[Comment (JK): ...]" is a reviewer's remark and no part of the protocol;
CriticMarkup ("{--old--}", "{++new++}", "{~~old~>new~~}", "{>>remark<<}") the same. The
labels are data (``lexicon/revisions.yaml``).  An online document's comments pasted at its
end ("[c]Ruth Okafor: 500 is what the insert says") are the thread about the text, not
steps; they and their markers in the text ("... 500 rpm.[c]") are blanked
(:func:`blank_doc_comments`).
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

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


_CRITIC = lazy_re(r"\{(?:--(?P<gone>[^{}]*?)--|\+\+(?P<new>[^{}]*?)\+\+"
                  r"|~~(?P<old>[^{}]*?)~>(?P<repl>[^{}]*?)~~|>>(?P<remark>[^{}]*?)<<"
                  r"|==(?P<marked>[^{}]*?)==)\}")
"""CriticMarkup: deletion, insertion, substitution, comment, highlight."""


@cache
def _revision_mark() -> re.Pattern[str]:
    """'[deleted: ...]', '[Inserted (JK): ...]', '[Comment (MP): ...]': a bracket opened by a
    label of the table, an optional name in parentheses and a colon; it may span lines."""
    data = lexicon("revisions.yaml")
    groups = []
    for kind in ("deleted", "inserted", "comment"):
        words = sorted(data[kind], key=lambda w: (-len(w), w))
        groups.append(f"(?P<{kind}>" + "|".join(
            re.escape(w).replace(r"\ ", r"\s+") for w in words) + ")")
    return re_compile(r"\[\s*(?:" + "|".join(groups) + r")(?:\s*\([^()\[\]\n]{1,40}\))?"
                      r"\s*:\s*(?P<body>[^\[\]]*?)\s*\]", re.I)


def _blank(part: str) -> str:
    """Spaces for ``part``, its line breaks kept (the lines of the text stay where they are)."""
    return re.sub(r"[^\n]", " ", part)


def _keep_body(match: re.Match[str], body: str) -> str:
    """The match blanked except the group ``body``, which keeps its place and its words."""
    start, end = match.span(body)
    whole = match.group(0)
    offset = match.start()
    return (_blank(whole[:start - offset]) + whole[start - offset:end - offset]
            + _blank(whole[end - offset:]))


def _revised(match: re.Match[str]) -> str:
    if match.group("inserted"):
        return _keep_body(match, "body")
    return _blank(match.group(0))


def _critic(match: re.Match[str]) -> str:
    for kept in ("new", "repl", "marked"):
        if match.group(kept) is not None:
            return _keep_body(match, kept)
    return _blank(match.group(0))


def current_version(text: str) -> str:
    """``text`` as its tracked changes leave it, same length: deletions and comments blanked,
    insertions kept without their marks."""
    if "[" in text and ":" in text:
        text = _revision_mark().sub(_revised, text)
    if "{" in text:
        text = _CRITIC.sub(_critic, text)
    return text


_COMMENT_LINE = lazy_re(
    r"^[ \t]*\[(?P<mark>[a-z]{1,2})\][ \t]*[A-Z][\w.'’-]+(?:[ \t]+[A-Z][\w.'’-]+){0,3}[ \t]*:"
    r"[^\n]*", re.M)
"""A pasted comment: its marker, who wrote it, a colon and the remark ("[a]Ruth Okafor: ...")."""


def blank_doc_comments(text: str) -> str:
    """``text`` with the comments of a pasted online document blanked, same length: each
    comment line whose marker the text also cites, and those citing markers."""
    if "]" not in text:
        return text
    lines = list(_COMMENT_LINE.finditer(text))
    marks = {m.group("mark") for m in lines
             if re.search(rf"(?<=\S)\[{m.group('mark')}\]", text[:m.start()])}
    if not marks:
        return text  # "[a] Add 100 µL ..." items of a list: no comment thread
    for match in lines:
        if match.group("mark") in marks:
            text = text[:match.start()] + _blank(match.group(0)) + text[match.end():]
    cited = re.compile(rf"(?<=\S)\[(?:{'|'.join(sorted(marks))})\]")
    return cited.sub(lambda m: " " * len(m.group(0)), text)


def blank_struck(text: str) -> str:
    """``text`` with each crossed-out part blanked to spaces of the same length (tracked
    changes included: :func:`current_version`)."""
    text = blank_doc_comments(current_version(text))
    if "~~" in text:
        text = _TILDES.sub(_spaces, text)
    if "<" in text and re.search(r"<(?:del|s|strike)\b", text, re.I):
        text = _TAGS.sub(_spaces, text)
    if "\u0336" in text:
        text = _STROKED.sub(_spaces, text)
    return text
