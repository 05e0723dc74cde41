"""A project plan's task table (Gantt style): each task once, its duration only where it is
the plate's own time.

A plan lays out its tasks as a space-aligned table, "ID  Task  Start  Dur.  Mon  Tue ...",
with a bar of block characters under the days a task runs, and a task's text wraps into
the next lines of its column.  Read as prose, the start column ("Mon 10:00") and every
duration joined the steps (the 45 min a person takes to seed the plate became a wait), the
bars ran into the names, and wrapped lines ran into the next task.
:func:`plan_tables_as_items` finds the header line (its words in ``lexicon/plan_tables.yaml``:
a task column, a duration column, and a start column or calendar columns), and rewrites
each task as one bullet on its first line: the task's text with its wrapped lines, and its
duration when the task is a wait, a shake or a development ("Drug exposure, 37 °C" +
"72 h"); the start, the bars, the ID and the rulers are dropped.  The text keeps its lines
(a wrapped line becomes empty), so each step's line is still its source line.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_durations, find_volumes

_CELL = lazy_re(r"\S+(?: \S+)*")
"""A header cell: words one space apart (two or more spaces end the cell)."""

RULER = lazy_re(r"^[\s\-=─━_+|]*$")
"""A ruler line of a text table, "---  ------  ----" (or a blank line); the worksheet
tables' too."""

_REMARK = lazy_re(r"\([^()]*\)")


@cache
def _words() -> tuple[frozenset[str], frozenset[str], frozenset[str], re.Pattern[str],
                      re.Pattern[str]]:
    """(task, duration and start column names; a calendar column's pattern; a wait word's)."""
    data = lexicon("plan_tables.yaml")
    days = lexicon("weekdays.yaml")["days"]
    calendar = "|".join([*data["calendar_patterns"], *(re.escape(d) for d in days)])
    waits = "|".join(re.escape(w) for w in data["wait_words"])
    return (frozenset(data["task_columns"]), frozenset(data["duration_columns"]),
            frozenset(data["start_columns"]), re.compile(rf"(?:{calendar})\.?", re.I),
            re.compile(rf"\b(?:{waits})", re.I))


def _name(cell: str) -> str:
    return " ".join(cell.lower().rstrip(".:").split())


def _header(line: str) -> tuple[int, int, int, int | None] | None:
    """(task column, duration column, start column or -1, where the calendar columns begin)
    of a plan table's header line, each a character position; None for any other line."""
    tasks, durations, starts, calendar, _ = _words()
    cells = [(m.start(), m.group()) for m in _CELL.finditer(line)]
    if len(cells) < 3:
        return None
    task = next((at for at, cell in cells if _name(cell) in tasks), None)
    duration = next((at for at, cell in cells if _name(cell) in durations), None)
    start = next((at for at, cell in cells if _name(cell) in starts), -1)
    days = [at for at, cell in cells if calendar.fullmatch(cell.strip())]
    if task is None or duration is None or duration < task or (start < 0 and len(days) < 2):
        return None  # a step table's "Time" column is the step's own: no plan without a calendar
    return task, duration, start, (days[0] if days else None)


def _cells(line: str, header: tuple[int, int, int, int | None]) -> tuple[str, str, str]:
    """(the ID, the task text and the duration) of one row line, cut at the header's columns."""
    task, duration, start, days = header
    bounds = sorted(at for at in (task, duration, start, days) if at is not None and at >= 0)

    def cell(at: int) -> str:
        later = [b for b in bounds if b > at]
        return line[at:later[0] if later else len(line)].strip()

    return line[:task].strip(), cell(task), cell(duration)


def _is_wait(task: str) -> bool:
    """The task is the plate's own time (a wait, a shake, a development), no work of hands."""
    bare = _REMARK.sub(" ", task)
    return bool(_words()[4].search(bare)) and not find_volumes(bare)


def _item(task: str, duration: str) -> str:
    """The task as one bullet: with its duration when that is the plate's own time and the
    task states no number of its own ("Attach o/n, 37 °C" + "16–24 h": the column is exact)."""
    own = any(any(c.isdigit() for c in hit.text) for hit in find_durations(task))
    if duration and _is_wait(task) and not own and find_durations(duration):
        return f"- {task.rstrip(' ,;')}, {duration}"
    return f"- {task}"


def plan_tables_as_items(text: str) -> str:
    """``text`` with each plan table's rows rewritten as task bullets (see module); ``text``
    itself when it holds no plan table."""
    if "  " not in text:
        return text
    out: list[str] = []
    header: tuple[int, int, int, int | None] | None = None
    row, task_text, task_duration = -1, "", ""  # the output line of the open task, its cells
    seen = False  # the table has had a task: a ruler now ends it

    def close() -> None:
        nonlocal row
        if row >= 0:
            out[row] = _item(task_text, task_duration)
        row = -1

    for line in text.split("\n"):
        if header is None:
            header = _header(line) if "  " in line else None
            out.append("" if header else line)
            seen = False
            continue
        if RULER.match(line):
            close()
            if seen or not line.strip():
                header = None
            out.append(line if not line.strip() else "")
            continue
        ident, task, duration = _cells(line, header)
        if not ident and not duration and row >= 0 and task:
            task_text = f"{task_text} {task}"  # a wrapped line of the task's text
            out.append("")
            continue
        close()
        if not task:
            out.append(line)
            continue
        row, task_text, task_duration, seen = len(out), task, duration, True
        out.append(line)
    close()
    return "\n".join(out)
