"""Clock times in lab-notebook text: when a step was done, not what or how long.

"12:55 Goat anti-mouse IgG-HRP added", "10:40 - washed 3x", "t=0 TMB added", "[14:20] read":
the opening time stamp is no part of the liquid's name and no duration ("12:55" is not
12 min 55 s).  :func:`blank_time_stamps` blanks each line's opening stamp (same length: the
offsets of the text stay valid), and writes a clock interval as the time it spans
("incubate from 10:15 to 11:45" -> "incubate for 90 min", padded to the same length).
A ratio at a line's start ("1:50 in PBS") is no stamp: a stamp has a two-digit hour, or
am/pm/h after it.  A clock with "h" whose line goes on with what lasted that long
("01:30 h incubation at RT", ``lexicon/time_stamps.yaml``) is a duration, left in place.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.verbs import clause_verb

_CLOCK = r"(?:(?:[01]\d|2[0-3]):[0-5]\d(?:\s*(?:am|pm|h)\b)?|\d:[0-5]\d\s*(?:am|pm|h)\b)"
_RELATIVE = (r"(?:[tT](?:[ \t]*[=+][ \t]*|(?=0\b))\d+(?:[.,]\d+)?[ \t]*"
             r"(?:(?:hours?|hrs?|h)(?:[ \t]*\d{1,2}(?:'|′|min\b|m\b)?)?(?![A-Za-z])|'|′|"
             r"(?:min|mins|minutes|s|sec)\b)?(?![\d.,]|[ \t]*(?:°|º|℃))"
             # before the start ("T-45 min", "T-45 -> T+0"): with its unit or its range, so
             # that a "T-75 flask" stays a flask
             r"|[tT][ \t]*[-−–][ \t]*\d+(?:[.,]\d+)?[ \t]*(?:(?:hours?|hrs?|h|min|mins|minutes)\b"
             r"|'|′|(?=[ \t]*(?:->|→))))")
"""A time relative to the run's start: "t=0", "t+15'", "T+2 h", "t+3h05", "t0" (a notebook's
clock of the run: when a step was done, never how long it lasted)."""
_STAMP_PARTS = (
    r"^(?P<lead>[ \t]*(?:[-*•]\s+|\d{1,3}[.)]\s+)?)(?P<stamp>[\[(]?", r"[\])]?"
    r"|[\[(]?" + _RELATIVE + r"(?:[ \t]*(?:→|->|-|–|to)[ \t]*" + _RELATIVE + r")?[\])]?"
    r"(?:[ \t]*\([ \t]*(?:[01]?\d|2[0-3])[:.h][0-5]\d[ \t]*\))?)"
    r"(?P<sep>[ \t]*[-–—:)][ \t]*|[ \t]+|$)")
_STAMP = lazy_re(_STAMP_PARTS[0] + _CLOCK + _STAMP_PARTS[1], re.I)
"""A time stamp that opens a line (after a bullet or list number), with its separator."""
_LOOSE_STAMP = lazy_re(_STAMP_PARTS[0] + r"(?:[01]?\d|2[0-3]):[0-5]\d(?!\d)" + _STAMP_PARTS[1],
                       re.I)
"""The same with a one-digit hour ("9:05 sera added"): in a notebook whose lines keep time."""
_CLOCK_HEAD = lazy_re(r"(?m)^[ \t]*(?:[-*•][ \t]+)?\[?(?P<h>[01]?\d|2[0-3]):(?P<m>[0-5]\d)(?![\d:])"
                      r"\]?[ \t]*[-–—:)]?[ \t]+(?!(?:in|of|with|dilution|dil|ratio|x|to)\b)"
                      r"[A-Za-z~(\d]", re.I)
"""A clock that opens a line and goes on with a record, not with a ratio's liquid ("1:50 in
PBS", "1:10 dilution")."""
_INTERVAL = lazy_re(
    r"\bfrom[ \t]+(?P<a>(?:[01]?\d|2[0-3]):[0-5]\d)[ \t]*(?:h[ \t]*)?(?:to|until|till|-|–)[ \t]*"
    r"(?P<b>(?:[01]?\d|2[0-3]):[0-5]\d)(?:[ \t]*h\b)?", re.I)


def _minutes(clock: str) -> int:
    hours, minutes = clock.split(":")
    return int(hours) * 60 + int(minutes)


def _interval(match: re.Match[str]) -> str:
    span = _minutes(match.group("b")) - _minutes(match.group("a"))
    if span <= 0:
        return match.group(0)  # over midnight or backwards: left for the reader to see
    said = f"for {span} min"
    return said + " " * (len(match.group(0)) - len(said)) if len(said) <= len(
        match.group(0)) else match.group(0)


@cache
def _lasting_words() -> tuple[str, ...]:
    return tuple(word.lower() for word in lexicon("time_stamps.yaml")["lasting_words"])


def _blank(match: re.Match[str]) -> str:
    rest = match.string[match.end():match.end() + 20]  # (the line: blank_time_stamps' unit)
    stamp = match.group("stamp")
    if stamp[:1].lower() != "t" and re.match(r"\s*(?:dilution|dil\b|ratio)", rest, re.I):
        return match.group(0)  # "10:40 dilution": a ratio after all
    if stamp.rstrip("])").lower().endswith("h") and rest.lstrip().lower().startswith(
            _lasting_words()):
        return match.group(0)  # "01:30 h incubation": how long, not when
    width = len(stamp) + len(match.group("sep"))
    if match.group("lead").strip() or width < 2:
        return match.group("lead") + " " * width
    # a bullet in its place: the stamp opened a record of its own, and so does the rest
    return match.group("lead") + "-" + " " * (width - 1)


_CELL_BORDER = lazy_re(r"^(?P<lead>[ \t]*-?[ \t]*)\|")
"""The border after a time cell ("T+5      | Move ..."), or a row's wrapped line ("  | same
position ..."): a table of times and what happens, whose stamp is blanked."""


def _spaces(match: re.Match[str]) -> str:
    return match.group("lead") + " "


_BEFORE_START = lazy_re(r"[ \t]*[tT][ \t]*[-−–][ \t]*\d")
"""A line that opens with a time before the run's start ("T-45 min | ...")."""
_RUN_MARKS = ("t=", "t+", "T=", "T+", "t =", "t +", "T =", "T +", "t0", "T0", "T-", "t-")
_RUN_CLOCK = lazy_re(r"(?m)^[ \t]*(?:[-*•][ \t]+)?[\[(]?" + _RELATIVE)


def run_start_line(text: str) -> int | None:
    """The number (from 1) of the first line that opens with a time relative to the run's
    start ("t=0 ...", "t+4' ..."): the timed run begins there, so a preparation heading above
    it ("prep (bench):") no longer covers what follows.  None when no line does."""
    if not any(map(text.__contains__, _RUN_MARKS)):
        return None
    hit = _RUN_CLOCK.search(text)
    return None if hit is None else text.count("\n", 0, hit.start()) + 1


_DANGLING = lazy_re(r"(?:[,(/+&-]|\b(?:a|an|the|of|at|in|on|to|for|with|and|or|by|from|"
                    r"into|per|then|than|gets?|got|receives?|received|given|adds?|added)\b)\s*$",
                    re.I)
"""A line that ends in mid-phrase (or on a verb waiting for its object: "col 12 gets"): the
line below goes on with it."""


_RECORD_END = lazy_re(r"(?:\d|[)\]%]|\b(?:[µμu]l|ml|min|h|rpm|nm|rt|c|dup|trip)\.?)\s*$", re.I)
"""A record that ends complete: on a quantity, a closing bracket or a unit."""


def _record_under_stamp(line: str, above: str) -> tuple[str, bool]:
    """An indented line under a stamped record ("10:45 added 50 µl HRP (1:10k)" / "      30
    min RT, shaker") is a record of its own - a bullet in its first blank - when it opens
    with a quantity or a verb, or the line above ends complete (on a quantity, a bracket or
    a unit); a line above that ends in mid-phrase ("... incubate at" / "      37 °C", "added
    100 µl diluted" / "      conjugate") goes on.  The flag: records go on."""
    indent = len(line) - len(line.lstrip(" \t"))
    if indent < 2 or not line.strip():
        return line, False
    if _DANGLING.search(above):
        return line, True
    body = line.strip()
    if body[:1] in "-*•":
        return line, True  # a bullet of its own already (a struck record's, parse.struck)
    opens = body[:1].isdigit() or body[:1] in "~±≈" or (
        (hit := clause_verb(body)) is not None and hit.start == 0)
    if not opens and not _RECORD_END.search(above):
        return line, True
    return line[:indent - 2] + "- " + line[indent:], True


def _clock_heads(text: str) -> bool:
    """True when three or more lines open with a clock and the clocks never go back: the
    text is a timed record, and "9:05" opens a record as "09:05" does."""
    times = [int(m.group("h")) * 60 + int(m.group("m")) for m in _CLOCK_HEAD.finditer(text)]
    return len(times) >= 3 and all(a <= b for a, b in zip(times, times[1:], strict=False))


_TICKS = str.maketrans({"✓": " ", "✔": " ", "☑": " ", "✅": " "})
"""Done marks, each one character: a blank of the same length keeps the spans."""


def blank_time_stamps(text: str) -> str:
    """``text`` with opening time stamps blanked and clock intervals as durations (see module),
    and a record's done marks ("✓", "✔", "☑") blanked: a ticked line is still the step."""
    if "✓" in text or "✔" in text or "☑" in text or "✅" in text:
        text = text.translate(_TICKS)
    if ":" in text or "=" in text or "t+" in text or "T+" in text or "t +" in text \
            or "T +" in text or "T-" in text or "t-" in text:
        lines = text.split("\n")
        stamp = _LOOSE_STAMP if _clock_heads(text) else _STAMP
        stamped = False  # the line above opened with a stamp (or is a record under one)
        for index, line in enumerate(lines):
            # a stamp stands in a line's first characters: the pattern only runs where one of
            # its marks does (a line-anchored pattern over the whole text tried every character)
            head = line[:16]
            colon = head.find(":")
            if "=" in head or "+" in head or (colon > 0 and head[colon - 1].isdigit()
                                              and head[colon + 1:colon + 3].isdigit()) or (
                    _BEFORE_START.match(head)):
                blanked = stamp.sub(_blank, line, count=1)
                stamped = blanked != line
                if stamped:  # "T+5  | Move 50 uL ...": the stamp's cell border goes with it
                    blanked = _CELL_BORDER.sub(_spaces, blanked, count=1)
                lines[index] = blanked
            elif stamped and _CELL_BORDER.match(line):
                lines[index] = _CELL_BORDER.sub(_spaces, line, count=1)  # the row's next line
            elif stamped:
                lines[index], stamped = _record_under_stamp(line, lines[index - 1])
        text = "\n".join(lines)
    if "from" in text.lower() and ":" in text:
        text = _INTERVAL.sub(_interval, text)
    return text


_TIMER_COLUMN = lazy_re(
    r"\.(?P<gap>[ \t]{2,})(?P<timer>\d{1,3}:[0-5]\d:[0-5]\d|overnight|o/n)[ \t]*$",
    re.I | re.M)
"""A step line with its timer in a column of its own after the sentence ("Incubate at room
temperature.   01:00:00", "... overnight at 4 °C.   Overnight"), as protocols.io prints it."""


def timers_into_steps(text: str) -> str:
    """``text`` with each timer column moved inside its step's sentence (the period goes after
    the timer, the length stays, so spans hold): the timer is the step's time, where it read
    as a sentence of its own and the step had none."""
    if ":" not in text and "overnight" not in text.lower() and "o/n" not in text.lower():
        return text
    return _TIMER_COLUMN.sub(lambda m: f"{m.group('gap')}{m.group('timer')}.", text)
