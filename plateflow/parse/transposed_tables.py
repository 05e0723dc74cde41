"""A step table written on its side (steps are columns), written back as a step table.

A run card may lay out its steps left to right: the header row names the steps ("| Step 1 |
Step 2 | ..."), each later row is one field of every step ("What | enzyme | substrate",
"Volume | 10 uL | 5 uL", "Time | - | 15 min"), and a cell that wraps goes on in the next
line, whose label cell is empty.  Read row by row, every field became a step of its own
("What" added, "Volume" added) and no step was whole.  :func:`transposed_tables_as_rows`
finds a header whose cells after the first all name a numbered step
(``lexicon/transposed_tables.yaml``) over rows whose labels name step-table columns (an
action and one more, :func:`plateflow.parse.tables._column_roles`), and writes the block in
place as the step table it means: the header line becomes "| Step | What | Volume | ... |",
the lines under it one step each (a wrapped cell joined into one), the lines left over
empty.  The text keeps its lines (a table with more steps than lines gets the few lines it
needs at its end), so the line numbers before and in the table stay valid.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.tables import _column_roles

_MIN_STEPS = 2
_RULE = lazy_re(r"^[\s|:+=-]*-[\s|:+=-]*$")
"""A ruled line between the header and the rows: "----+-----+----", "|---|---|"."""


@cache
def _step_cell() -> re.Pattern[str]:
    data = lexicon("transposed_tables.yaml")
    words = "|".join(re.escape(w) for w in data["step_words"])
    return re.compile(rf"(?:{words})\s*(?:\d{{1,2}}[a-z]?|[ivx]{{1,4}})\.?", re.I)


def _steps(line: str) -> int:
    """How many step columns ``line`` heads (its trailing cells that name a step), or 0."""
    if line.count("|") < _MIN_STEPS - 1:
        return 0
    cells = [cell.strip() for cell in line.split("|")]
    if line.rstrip().endswith("|"):
        cells.pop()  # a closing bar
    count = 0
    for cell in reversed(cells):
        if not _step_cell().fullmatch(cell.strip("*_ ")):
            break
        count += 1
    label = cells[:len(cells) - count]
    if count < _MIN_STEPS or len(label) > 2 or (len(label) == 2 and label[0]):
        return 0  # a label cell or none before the steps ("| | Step 1 |": an opening bar)
    return count


def _row(line: str, steps: int) -> tuple[str, list[str]] | None:
    """The label and the ``steps`` values of one row, or None for a line of another shape.

    A row has a label cell and one cell a step, between bars; an opening or a closing bar
    adds an empty cell at its end (a row's last value may be empty too: "| x |  |")."""
    cells = [cell.strip() for cell in line.split("|")]
    if len(cells) == steps + 3 and not cells[0] and not cells[-1]:
        cells = cells[1:-1]
    elif len(cells) == steps + 2:
        if not cells[-1] and line.rstrip().endswith("|"):
            cells.pop()
        elif not cells[0] and line.lstrip().startswith("|"):
            cells.pop(0)
        else:
            return None
    if len(cells) != steps + 1:
        return None
    return cells[0].strip(" *_:"), cells[1:]


def _fields(lines: list[str], start: int, steps: int) -> tuple[list[tuple[str, list[str]]], int]:
    """The fields of the table under the header line ``start`` (label, one value a step) and
    the index of the line after the table; wrapped cells are joined to the field above."""
    fields: list[tuple[str, list[list[str]]]] = []
    end = start + 1
    for end in range(start + 1, len(lines) + 1):
        if end == len(lines):
            break
        line = lines[end]
        if _RULE.match(line) and line.strip():
            continue
        row = _row(line, steps) if "|" in line else None
        if row is None:
            break
        label, values = row
        if label:
            fields.append((label, [[v] if v else [] for v in values]))
        elif fields:
            for parts, value in zip(fields[-1][1], values, strict=True):
                if value:
                    parts.append(value)
        else:
            break
    return [(label, [" ".join(parts) for parts in values]) for label, values in fields], end


def transposed_tables_as_rows(text: str) -> str:
    """``text`` with each step table written on its side turned back into one step a row
    (module doc); ``text`` itself when it has none."""
    if text.count("|") < 2:
        return text
    lines = text.split("\n")
    index = 0
    changed = False
    while index < len(lines):
        steps = _steps(lines[index]) if "|" in lines[index] else 0
        if not steps:
            index += 1
            continue
        fields, end = _fields(lines, index, steps)
        labels = [label for label, _ in fields]
        if len(fields) < 2 or _column_roles(labels) is None:
            index += 1
            continue
        rows = ["| Step | " + " | ".join(labels) + " |"]
        rows += ["| " + " | ".join([str(step + 1)] + [values[step] or "-" for _, values in fields])
                 + " |" for step in range(steps)]
        block = end - index
        if len(rows) > block:
            rows[block - 1:] = ["\n".join(rows[block - 1:])]
        lines[index:end] = rows + [""] * (block - len(rows))
        changed = True
        index = end
    return "\n".join(lines) if changed else text
