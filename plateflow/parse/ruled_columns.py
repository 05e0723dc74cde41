"""Two columns side by side with a ruled divider: each column read on its own, left first.

A run sheet may set two parallel procedures next to each other (a dilution plate on the
left, the assay plate on the right), divided by a vertical bar::

      PLATE D                         |  PLATE A
      --------------------------------+-----------------------------
      D.1 100 ul buffer in cols 2-8   |  A.1 50 ul substrate to all wells
      D.2 ...                         |  A.2 ...

Read line by line, each line mixed a step of one column with a step of the other.
:func:`split_ruled_columns` finds a run of at least :data:`MIN_LINES` lines that hold one bar
each in the same column (a rule line, "---+---", may cross it), and writes the left column's
lines, a blank line, then the right column's (their common indentation taken off, an empty
cell left out; the rules go).  A line with two bars or more is a table's, which keeps them.
"""

from __future__ import annotations

from plateflow.parse.lazy import lazy_re

MIN_LINES = 4
"""Fewer divided lines are no two-column layout (a stray bar or two)."""
_BARS = "|│┃"
_RULE = lazy_re(r"[ \t]*[-=─━_]{3,}[-=─━_+┼|│ \t]*")
"""A horizontal rule across both columns ("-----+-----")."""


def _divider(line: str) -> int | None:
    """The column of the line's only bar, or None."""
    found = [i for i, c in enumerate(line) if c in _BARS]
    return found[0] if len(found) == 1 else None


def split_ruled_columns(text: str) -> str:
    """``text`` with each ruled two-column run written column by column (else unchanged)."""
    if not any(bar in text for bar in _BARS):
        return text
    lines = text.split("\n")
    out: list[str] = []
    index = 0
    while index < len(lines):
        column = _divider(lines[index])
        end = index
        while column is not None and end < len(lines) and (
                _divider(lines[end]) == column or _RULE.fullmatch(lines[end])):
            end += 1
        divided = [ln for ln in lines[index:end] if not _RULE.fullmatch(ln)]
        if column is None or len(divided) < MIN_LINES or _one_sided(divided, column) or \
                _labelled_rows(divided, column):
            # every later start inside this run finds the same bar and a part of the same
            # run, as short or as one-sided: skip it whole (one line at a time made a text
            # of lone bars quadratic: 14 s for 8 kB)
            stop = max(end, index + 1)
            out.extend(lines[index:stop])
            index = stop
            continue
        lefts = [ln[:column].rstrip() for ln in divided]
        rights = [ln[column + 1:].rstrip() for ln in divided]
        out.extend(_dedent(lefts) + [""] + _dedent(rights) + [""])  # (a block of its own)
        index = end
    return "\n".join(out)


def _one_sided(lines: list[str], column: int) -> bool:
    """True when one side of the bar is (nearly) empty: a wiki table's "| cell" lines or a
    quote's bars, not two columns of text."""
    lefts = sum(1 for line in lines if line[:column].strip())
    rights = sum(1 for line in lines if line[column + 1:].strip())
    return lefts < 2 or rights < 2


LABEL_WIDTH = 16
"""A left cell no longer than this on every row is a row's label ("T+5", "Day 2, 09:00")."""


def _labelled_rows(lines: list[str], column: int) -> bool:
    """True when the left side only labels the rows ("T+5   | Move 50 uL supernatant ...",
    "Time | What happens"): a table read row by row, not two procedures side by side."""
    lefts = [line[:column].strip() for line in lines]
    rights = [line[column + 1:].strip() for line in lines]
    labels = [cell for cell in lefts if cell]
    if not labels or max(map(len, labels)) > LABEL_WIDTH:
        return False
    said = sum(map(len, rights)) / max(1, sum(1 for cell in rights if cell))
    return said > 2 * sum(map(len, labels)) / len(labels)


def _dedent(cells: list[str]) -> list[str]:
    """The column's non-empty cells, their common indentation taken off."""
    kept = [cell for cell in cells if cell.strip()]
    indent = min((len(cell) - len(cell.lstrip()) for cell in kept), default=0)
    return [cell[indent:] for cell in kept]
