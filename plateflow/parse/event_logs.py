"""An instrument's audit trail (one timestamped event a row), written as the events it records.

A plate reader or a liquid handler exports its run as an event log: a header row names a
time stamp, a user, an event and its details ("Timestamp | User | Event | Details"), each
row under it is one event ("2026-05-04 08:56:10 | jdoe | RUN_START | Kinetic: Absorbance
600 nm, interval 00:30:00"), and a long detail goes on in the next lines, whose time-stamp
cell is empty.  Read as a table with no step-table column, no row was a step: the log held
nothing to do.  :func:`event_logs_as_text` finds such a header (``lexicon/event_logs.yaml``)
and writes each event in place on its first line as a sentence: the event's name in words
and its details ("Run start: Kinetic: Absorbance 600 nm, ..."), a comment's details alone
and unquoted (an operator's own words: "plate prepped: ..."); the continuation lines are
joined into it and left empty.  Events that only keep the record (a log-in, a signature, a
cycle done, a temperature reached) are left out.  The text keeps its lines.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.tables import _column_roles

_MIN_EVENTS = 2
_RULE = lazy_re(r"^[\s|:+=-]*-[\s|:+=-]*$")  # "-----+-----", a row of dashes
_STAMP = lazy_re(r"\d{1,2}:\d{2}|\d{4}-\d{2}-\d{2}")
"""A time stamp's clock or date ("08:56:10", "2026-05-04"); a continuation's stamp is empty,
and a step table's "30 min" in its time column is none."""


@cache
def _words() -> dict[str, frozenset[str]]:
    data = lexicon("event_logs.yaml")
    return {key: frozenset(str(w) for w in value) for key, value in data.items()
            if key != "renamed"}


@cache
def _renamed() -> dict[str, str]:
    data = lexicon("event_logs.yaml")
    return {str(k): str(v) for k, v in data["renamed"].items()}


def _name(cell: str) -> str:
    return " ".join(re.sub(r"[_\-]+", " ", cell.strip(" *_:")).lower().split())


def _cells(line: str, header: str) -> list[str]:
    """The cells of ``line``, split at the bars as the header's (an opening or a closing bar of
    the header opens or closes every row; a row's empty first cell is its empty stamp)."""
    cells = [c.strip() for c in line.split("|")]
    if header.lstrip().startswith("|"):
        cells = cells[1:]
    if header.rstrip().endswith("|") and len(cells) > 1:
        cells = cells[:-1]
    return cells


def _columns(line: str) -> tuple[int, int, int] | None:
    """The time-stamp, event and details columns of an event log's header, or None."""
    if line.count("|") < 2:
        return None
    cells = [_name(c) for c in _cells(line, line)]
    words = _words()

    def find(kind: str) -> int | None:
        return next((i for i, c in enumerate(cells) if c in words[kind]), None)

    time, event, details = find("time_columns"), find("event_columns"), find("detail_columns")
    if time is None or event is None or details is None or len({time, event, details}) < 3:
        return None
    roles = _column_roles(cells) or {}
    if "volume" in roles.values():
        return None  # "Time | Action | Volume | Comment": a run sheet's step table, no log
    return time, event, details


def _kept(event: str) -> bool:
    """False for an event that only keeps the record (``bookkeeping``, ``status_endings``)."""
    words = _words()
    name = _name(event)
    return bool(name) and name not in words["bookkeeping"] and not any(
        name.endswith(" " + end) or name == end for end in words["status_endings"])


def _sentence(event: str, details: str) -> str:
    details = details.strip()
    if len(details) >= 2 and details[0] == details[-1] == '"':
        details = details[1:-1].strip()
    if _name(event) not in _words()["comment_events"]:
        label = _renamed().get(_name(event), _name(event)).capitalize()
        details = f"{label}: {details}" if details else label
    return details if details[-1:] in ".;!?" else f"{details}."  # one event, one sentence


def event_logs_as_text(text: str) -> str:
    """``text`` with each event log written as one sentence an event (module doc); ``text``
    itself when it has none."""
    if text.count("|") < 4:
        return text
    lines = text.split("\n")
    index, changed = 0, False
    while index < len(lines):
        columns = _columns(lines[index]) if "|" in lines[index] else None
        if columns is None:
            index += 1
            continue
        time, event, details = columns
        events: list[list] = []  # [first line, event, details]
        header, end = lines[index], index + 1
        while end < len(lines):
            line = lines[end]
            if "|" not in line:
                following = lines[end + 1] if end + 1 < len(lines) else ""
                if line.strip() and (_RULE.match(line) or "|" in following):
                    end += 1  # a rule, or a remark of the export between two rows
                    continue
                break
            cells = _cells(line, header)
            if len(cells) > max(columns):
                if _STAMP.search(cells[time]):
                    events.append([end, cells[event], cells[details]])
                elif events and not cells[event]:
                    events[-1][2] = f"{events[-1][2]} {cells[details]}".strip()
            end += 1
        if len(events) < _MIN_EVENTS:
            index = end
            continue
        for line in range(index, end):
            lines[line] = ""
        for first, name, said in events:
            if _kept(name):
                lines[first] = _sentence(name, said)
        changed = True
        index = end
    return "\n".join(lines) if changed else text
