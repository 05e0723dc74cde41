"""Long reader tables: one row per well (``well,value``), with optional wavelength and time.

A ``time`` column (or ``cycle``/``read``) makes the table a kinetic read: one row per
well and time point.
"""

from __future__ import annotations

from plateflow.analysis.reads_cells import (
    ROW_RE,
    WELL_RE,
    Frame,
    Row,
    cycle_header,
    number,
    time_header,
    time_value,
    wavelength_label,
)
from plateflow.analysis.reads_grid import header_columns
from plateflow.errors import InputError
from plateflow.model.layout import PlateFormat, PlateSize

_VALUE_NAMES = ("value", "od", "absorbance", "abs", "signal", "reading", "result")
_WAVELENGTH_NAMES = ("wavelength", "wl", "lambda", "nm")


def long_start(rows: list[Row]) -> int | None:
    """Index of a long table's first row (its header, if any), or None for a grid file."""
    for index, (_, cells) in enumerate(rows[:40]):
        lowered = [c.lower() for c in cells]
        if "well" in lowered:
            return index
        if header_columns(cells) is not None:
            return None  # a grid header comes first
    first = rows[0][1]
    if first and WELL_RE.match(first[0]) and not ROW_RE.match(first[0]):
        return 0
    return None


def parse_long(rows: list[Row], where: str) -> tuple[PlateSize, list[Frame]]:
    """The table's values, one frame per wavelength and time point."""
    header = [c.lower() for c in rows[0][1]]
    time_col = cycle_col = None
    factor: float | None = None
    if "well" in header:
        well_col = header.index("well")
        value_col = next((header.index(n) for n in _VALUE_NAMES if n in header), None)
        if value_col is None:
            raise InputError(
                f"{where} {rows[0][0]}: the header names no value column "
                f"(call it one of {', '.join(_VALUE_NAMES)})"
            )
        wl_col = next((header.index(n) for n in _WAVELENGTH_NAMES if n in header), None)
        for index, cell in enumerate(rows[0][1]):
            is_time, unit = time_header(cell)
            if is_time and time_col is None:
                time_col, factor = index, unit
            elif cycle_header(cell) and cycle_col is None:
                cycle_col = index
        body = rows[1:]
    else:
        well_col, value_col = 0, 1
        wl_col = 2 if any(len(cells) > 2 and cells[2] for _, cells in rows) else None
        body = rows
    entries: list[tuple[int, str, tuple[str, float | None, int | None], float]] = []
    for line, cells in body:
        well = cells[well_col] if well_col < len(cells) else ""
        if not WELL_RE.match(well):
            raise InputError(f"{where} {line}: '{well}' is not a well name (expected e.g. A1)")
        text = cells[value_col] if value_col < len(cells) else ""
        label = wavelength_label(_cell(cells, wl_col))
        seconds = None if time_col is None else \
            time_value(_cell(cells, time_col), factor, f"{where} {line}, time")
        cycle = None if cycle_col is None else \
            int(number(_cell(cells, cycle_col), f"{where} {line}, read number"))
        value = number(text, f"{where} {line}, well {well}")
        entries.append((line, well, (label, seconds, cycle), value))
    if not entries:
        raise InputError(f"{where} {rows[0][0]}: a header but no well rows follow it")
    size = size_for([(line, well) for line, well, _, _ in entries], where)
    plate = PlateFormat(size=size)
    frames: dict[tuple[str, float | None, int | None], Frame] = {}
    for line, well, key, value in entries:
        label, seconds, cycle = key
        frame = frames.setdefault(key, Frame(
            line=line, values={}, wavelength=label, time_s=seconds, cycle=cycle))
        name = plate.normalize(well)
        if name in frame.values:
            raise InputError(f"{where} {line}: well {name} is listed twice"
                             + _at(label, seconds, cycle))
        frame.values[name] = value
    return size, list(frames.values())


def _cell(cells: list[str], column: int | None) -> str:
    return cells[column] if column is not None and column < len(cells) else ""


def _at(label: str, seconds: float | None, cycle: int | None) -> str:
    parts = [f"{label} nm"] if label else []
    if seconds is not None:
        parts.append(f"time {seconds:g} s")
    if cycle is not None:
        parts.append(f"read {cycle}")
    return f" at {', '.join(parts)}" if parts else ""


def size_for(entries: list[tuple[int, str]], where: str) -> PlateSize:
    """The smallest plate (96 or 384) holding every (line, well) entry."""
    for size in (96, 384):
        plate = PlateFormat(size=size)
        if all(_on_plate(plate, well) for _, well in entries):
            return size  # type: ignore[return-value]
    line, bad = next((ln, w) for ln, w in entries if not _on_plate(PlateFormat(size=384), w))
    raise InputError(
        f"{where} {line}: well {bad} is on neither a 96-well (A1-H12) nor a 384-well "
        "(A1-P24) plate"
    )


def _on_plate(plate: PlateFormat, well: str) -> bool:
    try:
        plate.position(well)
    except Exception:
        return False
    return True
