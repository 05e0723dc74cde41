"""Lines under a step that each label their own wells: "rows A-D: 100 uL urea" over "rows
E-H: 100 uL PBS-T only".

A list item may go on in indented lines that each give a part of the plate its liquid
("9) Elution:" / "   rows A-D: 100 uL 8 M urea" / "   rows E-H: 100 uL PBS-T only" /
"   leave 10 min RT").  The item is one sentence, and read as one the lines ran together
into a single addition ("8 M urea rows E-H" to rows A-D): the second liquid was lost.
:func:`split_labelled_lines` writes "; " in the indentation of each such line after the
first (its last two blanks: same length), where at least two lines in a row label wells and
a volume, and of the line after them at the same indentation, so that the clause splitter
cuts there as it cuts "...; columns 11-12: 100 µL diluent" (a bullet instead made the item's
first line a heading, and "3) controls" is a section of no plate work).  A label is the one
the clause splitter reads after ";" ("rows A-D:", "columns 11-12 =", "B2-G11:"); three
blanks at least, so that the lines are indented under the item.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_LABELLED = lazy_re(
    r"^(?P<indent>[ \t]{3,})(?:(?:the\s+)?(?:rows?|columns?|cols?\.?|wells?)\s+[A-P0-9][^:;,.=\n]"
    r"{0,24}|[A-P]\d{1,2}(?:\s*[-–]\s*[A-P]\d{1,2})?)\s*[:=]\s*(?:~\s*)?\d", re.I)
"""An indented line that opens with its wells and a volume ("   rows A-D: 100 uL X")."""
_MIN_LINES = 2


def _joined(line: str) -> str:
    indent = len(line) - len(line.lstrip(" \t"))
    return line[:indent - 2] + "; " + line[indent:]


def split_labelled_lines(text: str) -> str:
    """``text`` with "; " before each well-labelled line of a run after its first (module doc)."""
    if ":" not in text and "=" not in text:
        return text
    lines = text.split("\n")
    index = 0
    changed = False
    while index < len(lines):
        first = _LABELLED.match(lines[index])
        if first is None:
            index += 1
            continue
        indent = first.group("indent")
        end = index
        while end < len(lines) and (hit := _LABELLED.match(lines[end])) and \
                hit.group("indent") == indent:
            end += 1
        if end - index >= _MIN_LINES:
            for at in range(index + 1, end):
                lines[at] = _joined(lines[at])
            after = lines[end] if end < len(lines) else ""
            if after.startswith(indent) and after[len(indent):][:1] not in ("", " ", "\t", "-"):
                lines[end] = _joined(after)  # "   leave 10 min RT": the item's next line
            changed = True
        index = max(end, index + 1)
    return "\n".join(lines) if changed else text


__all__ = ["split_labelled_lines"]
