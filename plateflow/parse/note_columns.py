"""A two-column SOP flattened into text: the right column's remarks are no part of the steps.

A standard operating procedure laid out as a two-column table, the instruction on the left
and a remark on the right ("Step | Note"), loses its table when copied out of a document: each
row is written as one line, "4. Wash 1x with 100 µL DPBS | removes serum esterases that",
and a remark that wraps goes on in a line whose left half is empty (" | would cleave the
dye").  Read so, every line was a one-row table and the text held no step at all; read as
prose, the remarks ("not longer than 45 min", "also into column 12") would add to the steps
they explain.  :func:`note_columns_as_text` finds the header line whose cells name the two
columns (``lexicon/note_columns.yaml``) and drops, on that line and on each two-cell line
after it, the bar and the remark (the text keeps its lines, so each step's line number is
still its source line): the instructions are read as the numbered list they are, wrapped
lines joined, and the header's "Step" heads them.
"""

from __future__ import annotations

from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_TWO_CELLS = lazy_re(r"^(?P<left>[^|\n]*)\|(?P<right>[^|\n]*)$")
"""A line of two cells: one bar, no more (a Markdown table row has its outer bars too)."""


@cache
def _words() -> tuple[frozenset[str], frozenset[str]]:
    data = lexicon("note_columns.yaml")
    return frozenset(data["step_words"]), frozenset(data["note_words"])


def _cell(text: str) -> str:
    return " ".join(text.strip(" \t*_:#").lower().split())


def _is_header(line: str) -> bool:
    """``line`` is "Step | Note" (any wording of the two tables' words)."""
    cells = _TWO_CELLS.match(line)
    if cells is None:
        return False
    steps, notes = _words()
    return _cell(cells.group("left")) in steps and _cell(cells.group("right")) in notes


def note_columns_as_text(text: str) -> str:
    """``text`` with the remark column of a flattened two-column SOP blanked (from its bar to
    the line's end), from the header line on; ``text`` itself when it has no such header."""
    if "|" not in text:
        return text
    lines = text.split("\n")
    start = next((i for i, line in enumerate(lines) if "|" in line and _is_header(line)), None)
    if start is None:
        return text
    out = lines[:start]
    row = -1  # the line of the last row with an instruction
    for line in lines[start:]:
        cells = _TWO_CELLS.match(line) if "|" in line else None
        if cells is None:
            out.append(line)
            row = -1
            continue
        left = cells.group("left").strip()
        if row >= 0 and left[:1].islower():
            # the instruction wrapped within its narrow column ("add 10 µL digitonin" /
            # "stock to wells F1-F3"): one line again, as the row's first line
            out[row] += f" {left}"
            out.append("")
            continue
        # (the header keeps its left cell, "Step": the heading of the steps below it)
        out.append(cells.group("left").rstrip())
        row = len(out) - 1 if left else row
    return "\n".join(out)


