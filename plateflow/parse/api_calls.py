"""A robot script's text: its comment block, and its API calls (``protocol.delay(minutes=5)``).

Run sheets and script comment blocks describe the run with the calls the script makes
("Step 5: protocol.delay(minutes=5) - plate stays on deck", "ctx.delay(seconds=30)"); the
readers know the words for a wait, not the call.  :func:`calls_as_words` rewrites each delay
call as "wait 5 min" padded to the call's length, so every span of the text stays valid.

A protocol pasted as a script's comment block has a "#" before every line; read as Markdown,
a wrapped line ("#         to columns 1-6, new tips ...") became a heading over the steps
after it.  :func:`comment_block_as_text` blanks the marks of such indented lines (same
length) when most lines carry one.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_DELAY = lazy_re(
    r"\b[A-Za-z_]\w*\.delay\(\s*(?:(?:minutes|mins)\s*=\s*(?P<m>\d+(?:\.\d+)?)\s*,?\s*)?"
    r"(?:(?:seconds|secs)\s*=\s*(?P<s>\d+(?:\.\d+)?)\s*,?\s*)?(?:msg\s*=\s*[^()]{0,120})?\)")
"""An Opentrons-style delay call with its minutes and/or seconds (and an optional message)."""


def _wait(match: re.Match[str]) -> str:
    minutes, seconds = match.group("m"), match.group("s")
    if minutes is None and seconds is None:
        return match.group(0)  # "protocol.delay()" says no time: left as written
    parts = ([f"{minutes} min"] if minutes else []) + ([f"{seconds} s"] if seconds else [])
    words = "wait " + " ".join(parts)
    return words.ljust(len(match.group(0))) if len(words) <= len(match.group(0)) else \
        match.group(0)


def calls_as_words(text: str) -> str:
    """``text`` with each delay call written as the wait it is (same length)."""
    if ".delay(" not in text:
        return text
    return _DELAY.sub(_wait, text)


_COMMENT_MARK = lazy_re(r"(?m)^([ \t]*)(#+|//)(?=[ \t]|$)")
_INDENTED_MARK = lazy_re(r"(?m)^([ \t]*)(#+|//)(?=[ \t]{2,}\S)")
COMMENT_SHARE = 0.6
"""The share of non-empty lines that open with a comment mark for a text to be a comment
block (a Markdown text has a "#" only on its headings)."""


def comment_block_as_text(text: str) -> str:
    """``text`` without the comment marks that open its lines, where most lines have one."""
    if "#" not in text and "//" not in text:
        return text
    lines = [line for line in text.splitlines() if line.strip()]
    marked = sum(1 for line in lines if _COMMENT_MARK.match(line))
    if not lines or marked < COMMENT_SHARE * len(lines) or marked < 5:
        return text
    # only the marks before an indented line (a wrapped or nested line of the block): "# RUN"
    # and "# Step 1: ..." keep theirs, the block's headings and steps as they read
    return _INDENTED_MARK.sub(lambda m: m.group(1) + " " * len(m.group(2)), text)
