"""A chat thread pasted as the protocol: who sent each message and when is no word of it.

A thread copied from a messenger opens every message with its sender and the time it was
sent - "Dana 07:42   25ul std per well", "[07:42] Dana: seal, 1h RT", "15/12/2026, 07:42 -
Dana: wash 4x" - and a long message goes on in indented lines.  Left in, the head was read
as words of the step ("Dana 07:51 wash 4x" became a liquid) and the messages ran together
into one sentence.  :func:`blank_message_heads` blanks each head (same length: spans and
line numbers stay valid) and leaves a bullet in its place, so that each message is read as
the note it is; where at least three lines open with a head, at least one sender writes
twice, and the clocks never go back.

A message that asks ("80 not 90?", "and the 2 ul for the edge wells?") says what the asker
wonders, not what the plate gets: the steps are the statements that answer it, so a
question message is blanked as a whole.  The words that stand before a clock without being
a sender (a notebook's "Mon 09:00", "Day 2 10:00") are in ``lexicon/message_threads.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon


def _clock(n: int) -> str:
    return (rf"(?P<h{n}>[01]?\d|2[0-3])[:.](?P<m{n}>[0-5]\d)(?::[0-5]\d)?"
            rf"(?:[ \t]*(?P<ampm{n}>[ap]\.?m\.?))?")


def _name(n: int) -> str:
    return rf"(?P<name{n}>@?[A-Za-z][\w.'-]{{0,19}}(?:[ \t][A-Z][\w.'-]{{0,19}})?)"


_DATE = r"(?:\d{1,4}[./-]\d{1,2}[./-]\d{1,4},?[ \t]+)?"
_HEAD = lazy_re(
    r"(?m)^(?P<head>[ \t]*(?:"
    # "Dana 07:42   text", "Dana Lee, 7:42 AM: text"
    rf"{_name(0)},?[ \t]+\[?{_clock(0)}\]?(?:[ \t]{{2,}}|[ \t]*$|[ \t]*:[ \t]+)"
    # "[07:42] Dana: text", "15/12/2026, 07:42 - Dana: text", "[15.12.26, 07:42:10] Dana: text"
    rf"|\[?{_DATE}{_clock(1)}\]?(?:[ \t]*[-–—])?[ \t]+{_name(1)}:(?:[ \t]+|$)))")
"""A message's head at a line's start: its sender and its clock, in either order."""
_MIN_MESSAGES = 3


@cache
def _not_senders() -> frozenset[str]:
    return frozenset(str(w).lower() for w in lexicon("message_threads.yaml")["not_senders"])


def _group(match: re.Match[str], name: str) -> str | None:
    return match.group(name + "0") if match.group(name + "0") is not None else \
        match.group(name + "1")


def _minutes(match: re.Match[str]) -> int:
    hours, ampm = int(_group(match, "h") or 0), (_group(match, "ampm") or "").lower()[:1]
    if ampm == "p" and hours < 12:
        hours += 12
    elif ampm == "a" and hours == 12:
        hours = 0
    return hours * 60 + int(_group(match, "m") or 0)


def _heads(text: str) -> list[re.Match[str]]:
    """The message heads of ``text`` when it reads as a thread (module doc), else []."""
    heads = [m for m in _HEAD.finditer(text)
             if (_group(m, "name") or "").lstrip("@").split()[0].lower() not in _not_senders()]
    if len(heads) < _MIN_MESSAGES:
        return []
    senders = [(_group(m, "name") or "").lower() for m in heads]
    if len(set(senders)) == len(senders):
        return []  # nobody writes twice: a list of names with times, no conversation
    times = [_minutes(m) for m in heads]
    if any(b < a for a, b in zip(times, times[1:], strict=False)):
        return []
    return heads


def _message_end(text: str, start: int, heads_after: int) -> int:
    """Where the message whose text starts at ``start`` ends: its own line and the indented
    lines under it, up to the next head (``heads_after``) or a line that is not indented."""
    end = text.find("\n", start)
    while end != -1 and end + 1 < heads_after:
        nxt = text.find("\n", end + 1)
        line = text[end + 1:nxt if nxt != -1 else len(text)]
        if not line.strip() or not line[:1].isspace():
            break
        end = nxt
    return len(text) if end == -1 else end


def blank_message_heads(text: str) -> str:
    """``text`` with each message head of a thread blanked to a bullet and its question
    messages blanked whole (module doc); ``text`` itself when it is no thread."""
    if ":" not in text and "." not in text:
        return text
    heads = _heads(text)
    if not heads:
        return text
    chars = list(text)
    for index, head in enumerate(heads):
        start, end = head.span("head")
        lead = len(head.group("head")) - len(head.group("head").lstrip(" \t"))
        width = end - start - lead
        after = heads[index + 1].start() if index + 1 < len(heads) else len(text)
        stop = _message_end(text, end, after)
        if text[end:stop].rstrip().endswith("?"):  # a question: no step of the run
            chars[start:stop] = [c if c == "\n" else " " for c in text[start:stop]]
            continue
        chars[start + lead:end] = list(("- " + " " * width)[:width]) if width >= 2 else \
            [" "] * width
    return "".join(chars)
