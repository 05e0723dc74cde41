"""Reading, writing and drawing plate layouts.

CSV format (one header row, one row per used well)::

    well,role,level,concentration,sample,replicate
    A1,blank,,,,1
    B1,calibrant,1,1000,,1
    A3,sample,,,S1,1

Only ``well`` and ``role`` are required. ``standard``/``std`` are accepted for
``calibrant``. An optional ``group`` column names well groups the protocol can aim at
(``NSB``, ``B0``, ``QC1``); it is written only when a well has one. Optional ``start``
and ``start_volume_ul`` columns say what a well holds before the run (cells seeded the
day before: ``medium (on cells)``, 100), ``start_volume_ul`` 0 for a coating alone;
written only when a well has one. JSON is the :class:`PlateLayout` model dumped as JSON.

A concentration may carry its unit and what it is of (``1000 pg/mL``, ``10 uM``, ``2.5 ug``,
``100 ng/mL EGF``) or be a sample's dilution (``1:100``, ``1/100``, ``100x``; written back in
a ``dilution`` column, which a layout may also give itself); a control's level may be its
name (``NC``): see :mod:`plateflow.model.layout_cells`.
"""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path

from pydantic import ValidationError

from plateflow.errors import LayoutError, problem_message
from plateflow.fileio import JSONInputError, loads_strict
from plateflow.model.layout import (
    PlateFormat,
    PlateLayout,
    PlateSize,
    WellAssignment,
    WellRole,
)
from plateflow.model.layout_cells import well_fields
from plateflow.model.plate_map import is_plate_map, map_records
from plateflow.regex_cache import compile as re_compile  # kept on disk

CSV_COLUMNS = ("well", "role", "level", "concentration", "sample", "replicate", "group",
               "start", "start_volume_ul", "dilution")

MAX_LAYOUT_BYTES = 5_000_000
"""A full 1536-well layout is about 80 kB; far larger files are refused, not parsed."""

_PLATE_LINE = re_compile(r"^#\s*plate\s*[:=]?\s*(\d+)(?:\s*-?\s*wells?)?\s*$", re.IGNORECASE)
"""A comment line declaring the plate, e.g. ``# plate: 384``."""


def _header_line(text: str) -> str:
    return next((ln for ln in text.splitlines() if ln.strip() and not ln.lstrip()
                 .startswith("#")), "")


def _delimiter(header: str) -> str:
    """Comma, or the semicolon / tab that spreadsheets in some locales write instead."""
    if "," in header:
        return ","
    if ";" in header:
        return ";"
    return "\t" if "\t" in header else ","


def _rows(text: str, delimiter: str) -> list[tuple[int, list[str]]]:
    """(line number, cells) of every non-blank row; LayoutError names the line of a broken
    one (an unclosed quote, a cell over the csv module's limit, a cell spanning lines)."""
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter, strict=True)
    rows: list[tuple[int, list[str]]] = []
    start = 1
    while True:
        try:
            row = next(reader)
        except StopIteration:
            return rows
        except csv.Error as exc:
            reason = str(exc)
            if "field larger than field limit" in reason:
                reason = f"a cell is longer than {csv.field_size_limit():,} characters"
            elif "end of data" in reason or "EOF" in reason:
                reason = 'a quote (") opened on this line is never closed'
            raise LayoutError(f"line {start}: {reason}") from None
        if any("\n" in cell or "\r" in cell for cell in row):
            raise LayoutError(f'line {start}: a quote (") opened on this line is closed only on '
                              f"line {reader.line_num}: close it on the same line")
        if any(cell.strip() for cell in row):
            rows.append((start, row))
        start = reader.line_num + 1


def _declared_size(rows: list[tuple[int, list[str]]], delimiter: str) -> PlateSize | None:
    for line, row in rows:
        if row[0].lstrip().startswith("#"):
            match = _PLATE_LINE.match(delimiter.join(row).strip().rstrip(delimiter).strip())
            if match:
                size = int(match.group(1))
                if size not in (96, 384, 1536):
                    raise LayoutError(f"line {line}: plate {size}: use 96, 384 or 1536")
                return size  # type: ignore[return-value]
    return None


def _fits_bigger(well: str) -> bool:
    for bigger in (384, 1536):
        try:
            PlateFormat(size=bigger).position(well)  # type: ignore[arg-type]
        except LayoutError:
            continue
        return True
    return False


def _list_records(rows: list[tuple[int, list[str]]]) -> list[tuple[int, dict[str, str]]]:
    """The rows of a list layout (a header ``well,role,...`` and a row a well) as cells."""
    header = [cell.strip().lower() for cell in rows[0][1]]
    if "well" not in header or "role" not in header:
        raise LayoutError(
            f"line {rows[0][0]}: the header must name at least 'well' and 'role' columns "
            f"(found {', '.join(h[:40] for h in header) or 'nothing'}); a plate map drawn as "
            "a grid starts with its column numbers instead (',1,2,...,12')"
        )
    unknown = [h for h in header if h not in CSV_COLUMNS]
    if unknown:
        raise LayoutError(
            f"line {rows[0][0]}: unknown column(s) {', '.join(h[:40] for h in unknown)} "
            f"(allowed: {', '.join(CSV_COLUMNS)})"
        )
    repeated = sorted({h for h in header if header.count(h) > 1})
    if repeated:
        raise LayoutError(f"line {rows[0][0]}: column(s) {', '.join(repeated)} appear twice")
    index = {name: header.index(name) for name in header}
    records: list[tuple[int, dict[str, str]]] = []
    for line, row in rows[1:]:
        if len(row) > len(header):
            raise LayoutError(f"line {line}: {len(row)} cells but the header has {len(header)}")
        cells = {name: (row[i].strip() if i < len(row) else "") for name, i in index.items()}
        if not cells["well"]:
            raise LayoutError(f"line {line}: the well cell is empty")
        records.append((line, cells))
    return records


def parse_layout_csv(text: str, size: PlateSize | None = None, name: str = "") -> PlateLayout:
    """Parse the CSV layout format.

    The plate is ``size`` when given, else the one a comment line declares (``# plate:
    384``), else 96.  A well off that plate is an error naming its line: a stray ``A13``
    never turns a 96-well layout into a 384-well one.  Other ``#`` lines are comments;
    ``;`` or tab may replace the comma (as the header line shows).  A plate map drawn as a
    grid (a header ``,1,2,...,12``, then a row per plate row) is read as well
    (:mod:`plateflow.model.plate_map`).
    """
    text = text.lstrip("\ufeff")
    if not text.strip():
        raise LayoutError(
            "the layout is empty: expected a header 'well,role,...' and one row a well"
        )
    delimiter = _delimiter(_header_line(text))
    all_rows = _rows(text, delimiter)
    declared = _declared_size(all_rows, delimiter)
    if size is not None and declared is not None and size != declared:
        raise LayoutError(f"the layout declares a {declared}-well plate but a {size}-well "
                          "plate was asked for: make them agree")
    rows = [(line, row) for line, row in all_rows if not row[0].lstrip().startswith("#")]
    if not rows:
        raise LayoutError("the layout has no header: expected 'well,role,...' on its first line")
    records = map_records(rows) if is_plate_map(rows[0][1]) else _list_records(rows)
    if not records:
        # An empty layout would compile every step into nothing: say so instead.
        raise LayoutError(
            f"the layout lists no wells: add one row per used well under the header on line "
            f"{rows[0][0]}, e.g. 'A1,sample'"
        )
    chosen = size or declared
    plate = PlateFormat(size=chosen or 96)
    wells: list[WellAssignment] = []
    seen: dict[str, int] = {}
    for line, cells in records:
        written = cells["well"]
        try:
            if len(written) > 8:
                raise LayoutError(f"'{written[:20]}...' is not a well name")
            well = plate.normalize(written)
        except LayoutError as exc:
            hint = ""
            if chosen is None and len(written) <= 8 and _fits_bigger(written):
                hint = (" (for a bigger plate pass --plate 384 or 1536, or put a line "
                        "'# plate: 384' in the file)")
            raise LayoutError(f"line {line}: {exc}{hint}") from None
        if well in seen:
            raise LayoutError(f"line {line}: duplicate well {well} (first on line {seen[well]})")
        seen[well] = line
        try:
            wells.append(WellAssignment(well=well, **well_fields(cells, line)))
        except ValidationError as exc:
            problem = exc.errors()[0]
            field = ".".join(str(p) for p in problem["loc"])
            where = f"{field}: " if field else ""
            raise LayoutError(
                f"line {line} (well {well}): {where}{problem_message(problem)}") from None
    return PlateLayout(plate=plate, wells=wells, name=name)


def layout_to_csv(layout: PlateLayout) -> str:
    """The layout in the CSV format above (used wells only, plate order)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    if layout.plate.size != 96:
        out.write(f"# plate: {layout.plate.size}\n")
    # The group and start columns only when a well has one: other layouts read as before.
    grouped = any(item.group is not None for item in layout.wells)
    started = any(item.start is not None for item in layout.wells)
    diluted = any(item.dilution is not None for item in layout.wells)
    columns = [*CSV_COLUMNS[:6], *(["group"] if grouped else []),
               *(["start", "start_volume_ul"] if started else []),
               *(["dilution"] if diluted else [])]
    writer.writerow(columns)
    order = {name: i for i, name in enumerate(layout.plate.wells())}
    for item in sorted(layout.wells, key=lambda w: order[w.well]):
        row = [
            item.well, item.role.value,
            item.label or "" if item.level is None else item.level,
            "" if item.concentration is None else " ".join(part for part in (
                repr(item.concentration).removesuffix(".0"), item.unit, item.analyte) if part),
            item.sample or "",
            "" if item.replicate is None else item.replicate,
        ]
        if grouped:
            row.append(item.group or "")
        if started:
            row += [item.start or "", "" if item.start_volume_ul is None
                    else repr(item.start_volume_ul).removesuffix(".0")]
        if diluted:
            row.append("" if item.dilution is None else f"1:{item.dilution:g}")
        writer.writerow(row)
    return out.getvalue()


def parse_layout_json(text: str, name: str = "", size: PlateSize | None = None) -> PlateLayout:
    """Parse a layout JSON (the :class:`PlateLayout` model); ``size``, when given, must be
    the file's plate."""
    try:
        data = loads_strict(text)
    except JSONInputError as exc:
        raise LayoutError(f"layout JSON: {exc}") from None
    try:
        layout = PlateLayout.model_validate(data)
    except ValidationError as exc:
        problem = exc.errors()[0]
        where = ".".join(str(p) for p in problem["loc"])
        raise LayoutError(f"layout JSON: {where}: {problem_message(problem)}") from None
    if size is not None and layout.plate.size != size:
        raise LayoutError(f"layout JSON: its plate has {layout.plate.size} wells but a "
                          f"{size}-well plate was asked for")
    if name and not layout.name:
        layout.name = name
    return layout


def read_layout(path: str | Path, size: PlateSize | None = None) -> PlateLayout:
    """Read a layout from a ``.csv`` or ``.json`` file (see :func:`parse_layout_csv`)."""
    path = Path(path)
    if path.is_dir():
        raise LayoutError(f"layout {path} is a folder: give the layout's .csv or .json file")
    try:
        if path.stat().st_size > MAX_LAYOUT_BYTES:
            raise LayoutError(f"layout file {path} is larger than {MAX_LAYOUT_BYTES // 10**6} "
                              "MB: a layout has one short row per well")
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise LayoutError(f"layout file {path} does not exist") from None
    except UnicodeDecodeError as exc:
        raise LayoutError(f"layout file {path} is not UTF-8 text (byte {exc.start}): save it "
                          "as UTF-8 CSV") from None
    except OSError as exc:
        raise LayoutError(f"cannot read layout file {path}: {exc.strerror}") from None
    if "\x00" in text[:8192]:
        raise LayoutError(f"layout file {path} is binary, not a CSV or JSON text file")
    try:
        if path.suffix.lower() == ".json":
            return parse_layout_json(text, name=path.stem, size=size)
        return parse_layout_csv(text, size=size, name=path.stem)
    except LayoutError as exc:
        raise LayoutError(f"layout {path.name}: {exc}") from None


def write_layout(layout: PlateLayout, path: str | Path) -> None:
    path = Path(path)
    if path.suffix.lower() == ".json":
        path.write_text(layout.model_dump_json(indent=2) + "\n", encoding="utf-8")
    else:
        path.write_text(layout_to_csv(layout), encoding="utf-8")


_SYMBOL = {
    WellRole.BLANK: "B", WellRole.CALIBRANT: "C", WellRole.SAMPLE: "S",
    WellRole.CONTROL: "Q", WellRole.EMPTY: ".",
}


def render_grid(layout: PlateLayout) -> str:
    """A plate map as text: one cell a well, B/C/S/Q for the roles and '.' for empty.

    Calibrants show their level (C1, C2 ...), samples their id when short.
    """
    plate = layout.plate
    width = 4 if plate.size <= 384 else 3
    lines = ["   " + "".join(f"{c:>{width}}" for c in range(1, plate.columns + 1))]
    for r in plate.row_names():
        cells = []
        for c in range(1, plate.columns + 1):
            item = layout.get(f"{r}{c}")
            if item is None:
                cells.append(".")
                continue
            text = _SYMBOL[item.role]
            if item.role is WellRole.CALIBRANT and item.level is not None:
                text += str(item.level)
            elif item.sample and len(item.sample) <= width - 1 and item.role is not WellRole.BLANK:
                text = item.sample
            cells.append(text[: width - 1])
        lines.append(f"{r:<3}" + "".join(f"{cell:>{width}}" for cell in cells))
    lines.append("B blank  C calibrant (level)  S sample  Q control  . empty")
    return "\n".join(lines)
