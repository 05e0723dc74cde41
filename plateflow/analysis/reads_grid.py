"""Plate grids in a reader export: a column header ``1..12`` (or ``1..24``) and rows A-H (A-P).

A file may hold several grids; the line above each (or the header's first cell) names
its wavelength ("450 nm") and, for a kinetic read, its time ("Time 0:02:00", "Read 3").
"""

from __future__ import annotations

from plateflow.analysis.reads_cells import ROW_RE, Frame, Row, number, time_label, wavelength_label
from plateflow.errors import InputError
from plateflow.model.layout import PlateFormat, PlateSize, row_name

_GRID_SHAPES: dict[int, PlateSize] = {12: 96, 24: 384}


def header_columns(cells: list[str]) -> int | None:
    """N when cells[1:] read 1, 2, ..., N (a grid's column header), else None."""
    numbers = [c for c in cells[1:] if c]
    if len(numbers) < 2:
        return None
    try:
        values = [float(c) for c in numbers]
    except ValueError:
        return None
    if values != [float(i) for i in range(1, len(values) + 1)]:
        return None
    return len(values)


def parse_grids(rows: list[Row], where: str, source: str) -> tuple[PlateSize, list[Frame]]:
    """Every grid of the file, with its labels, and the plate size they share."""
    frames: list[Frame] = []
    sizes: set[PlateSize] = set()
    previous_end = 0
    index = 0
    while index < len(rows):
        line, cells = rows[index]
        columns = header_columns(cells)
        if columns is None:
            index += 1
            continue
        frame = _grid_labels(rows, previous_end, index)
        frame.values, size, index = _read_grid(rows, index, columns, where)
        frames.append(frame)
        sizes.add(size)
        previous_end = index
    if not frames:
        stray = next((ln for ln, c in rows if c and ROW_RE.match(c[0])), None)
        hint = (
            f" (line {stray} starts like a plate row, but no column header '1,2,...,12' "
            "precedes it)" if stray else ""
        )
        raise InputError(
            f"{source}: found neither a plate grid (header row 1..12 or 1..24, rows A-H or A-P) "
            f"nor a well,value table{hint}"
        )
    if len(sizes) > 1:
        raise InputError(f"{source}: the grids are for different plate sizes ({sorted(sizes)})")
    return sizes.pop(), frames


def _grid_labels(rows: list[Row], start: int, header: int) -> Frame:
    """The wavelength and time named in the header's first cell or the lines since the last grid.

    The nearest label wins: a file's metadata at the top names the first grid only
    when nothing closer does.
    """
    frame = Frame(line=rows[header][0], values={})
    first = rows[header][1][0] if rows[header][1] else ""
    cells = [first] + [c for _, row in reversed(rows[start:header]) for c in row]
    for cell in cells:
        seconds, cycle, rest = time_label(cell)
        if frame.time_s is None and seconds is not None:
            frame.time_s = seconds
        if frame.cycle is None and cycle is not None:
            frame.cycle = cycle
        if not frame.wavelength:
            frame.wavelength = wavelength_label(rest)
    return frame


def _read_grid(
    rows: list[Row], header: int, columns: int, where: str
) -> tuple[dict[str, float], int, int]:
    header_line = rows[header][0]
    if columns not in _GRID_SHAPES:
        raise InputError(
            f"{where} {header_line}: the grid has {columns} columns; a 96-well grid has 12 "
            "and a 384-well grid 24"
        )
    size = _GRID_SHAPES[columns]
    plate = PlateFormat(size=size)
    values: dict[str, float] = {}
    index = header + 1
    expected = 0
    while index < len(rows):
        line, cells = rows[index]
        if not cells or not ROW_RE.match(cells[0]):
            break
        letter = cells[0].upper()
        if expected >= plate.rows or letter != row_name(expected):
            want = row_name(expected) if expected < plate.rows else "no further row"
            raise InputError(
                f"{where} {line}: grid row '{letter}' where {want} was expected "
                f"(a {size}-well grid has rows A-{row_name(plate.rows - 1)} in order)"
            )
        data = cells[1:]
        while len(data) > columns and not data[-1]:
            data.pop()
        if len(data) > columns:
            raise InputError(
                f"{where} {line}: row {letter} has {len(data)} values but the header has "
                f"{columns} columns"
            )
        for column, text in enumerate(data, start=1):
            if text:
                well = f"{letter}{column}"
                values[well] = number(text, f"{where} {line}, well {well}")
        expected += 1
        index += 1
    if expected != plate.rows:
        last = rows[index - 1][0]
        raise InputError(
            f"{where} {last}: the grid under line {header_line} has {expected} rows; a "
            f"{size}-well grid with {columns} columns has {plate.rows} "
            f"(A-{row_name(plate.rows - 1)})"
        )
    return values, size, index


