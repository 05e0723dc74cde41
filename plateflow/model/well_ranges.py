"""A list of wells written as the rectangles it is made of: "A1-H2, A3-H12", not 96 names.

``structured.txt`` prints each step as an instruction the rule parser reads back; a step on
explicit wells listed every name ("to wells A1, A2, A3, ... H12"), which nobody reads.  A
range "B2-G11" is the rectangle of rows B-G and columns 2-11 both for a person and for the
parser (:mod:`plateflow.parse.wells`), so the rectangles say the same wells.  The set is
kept exactly, and so is the order: each rectangle holds the next wells of the list, row by
row, which is how a range reads back.
"""

from __future__ import annotations

from plateflow.regex_cache import compile as re_compile  # kept on disk

_WELL = re_compile(r"([A-Z]{1,2})(\d{1,2})")


def _row_index(row: str) -> int:
    index = 0
    for char in row:
        index = index * 26 + (ord(char) - 64)
    return index - 1


def _row_name(index: int) -> str:
    name = ""
    index += 1
    while index:
        index, rest = divmod(index - 1, 26)
        name = chr(65 + rest) + name
    return name


def rectangles(wells: list[str]) -> list[tuple[int, int, int, int]] | None:
    """(first row, last row, first column, last column) of each rectangle, in the list's
    order: each rectangle's wells, row by row (as a range reads back: "A1-B2" is A1, A2, B1,
    B2), are the next wells of the list.  None when a name is no well name or a well is
    listed twice."""
    cells: list[tuple[int, int]] = []
    for well in wells:
        match = _WELL.fullmatch(well)
        if match is None:
            return None
        cells.append((_row_index(match.group(1)), int(match.group(2))))
    if len(set(cells)) != len(cells):
        return None
    out = []
    index = 0
    while index < len(cells):
        top, left = cells[index]
        width = 1
        while index + width < len(cells) and cells[index + width] == (top, left + width):
            width += 1
        height = 1
        while cells[index + height * width:index + (height + 1) * width] == [
                (top + height, left + c) for c in range(width)]:
            height += 1
        out.append((top, top + height - 1, left, left + width - 1))
        index += width * height
    return out


def wells_text(wells: list[str]) -> str:
    """``wells`` as rectangles ("A1-H2, A3-H12", "B5", "C1-C6"), or the names as given
    where they are no plain well names."""
    boxes = rectangles(wells)
    if boxes is None:
        return ", ".join(wells)
    parts = []
    for top, bottom, left, right in boxes:
        first = f"{_row_name(top)}{left}"
        parts.append(first if (top, left) == (bottom, right) else
                     f"{first}-{_row_name(bottom)}{right}")
    return ", ".join(parts)
