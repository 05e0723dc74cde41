"""Reading plate-reader exports: grid CSV, long CSV and Excel, one or two wavelengths.

Accepted shapes (the delimiter may be a comma, semicolon or tab):

* **grid** -- the layout most readers export: a header row ``,1,2,...,12``
  (24 for 384 wells) and one row per plate row ``A,0.12,0.13,...``.  Reader
  metadata above or between grids is skipped.  A file may hold several grids,
  one per wavelength; a line such as ``450 nm`` or ``Wavelength: 570`` above a
  grid (or the grid's top-left cell) names its wavelength.
* **long** -- one row per well: ``well,value`` or ``well,value,wavelength``
  (header optional; ``od``, ``absorbance``, ``abs`` and ``signal`` are also
  accepted as the value column name).
* **Excel** (``.xlsx``/``.xlsm``) -- either of the above on the first sheet
  (or the sheet named with ``sheet=``), read with openpyxl.

With two wavelengths the longer one is the reference and is subtracted from the
shorter one (450 - 570/620/630 for ELISA), unless ``measurement``/``reference``
say otherwise.  Every problem raises :class:`~plateflow.errors.InputError`
naming the line (or sheet row) and well.
"""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Sequence
from pathlib import Path

from plateflow.errors import InputError
from plateflow.model.analysis import PlateReads
from plateflow.model.layout import PlateFormat, PlateSize, row_name

MAX_READS_BYTES = 20_000_000
"""A reader export is at most a few hundred kB; anything far larger is refused."""

_GRID_SHAPES: dict[int, PlateSize] = {12: 96, 24: 384}
_VALUE_NAMES = ("value", "od", "absorbance", "abs", "signal", "reading", "result")
_WAVELENGTH_NAMES = ("wavelength", "wl", "lambda", "nm")
_WAVELENGTH_RE = re.compile(r"(?<!\d)(\d{3,4})(?:\.0+)?\s*(?:nm)?(?!\d)", re.IGNORECASE)
_WELL_RE = re.compile(r"^[A-Za-z]{1,2}0*\d{1,2}$")
_ROW_RE = re.compile(r"^[A-Pa-p]$")

Row = tuple[int, list[str]]
"""A non-empty input row: its 1-based line (or sheet row) number and its cells."""


def read_plate(
    path: str | Path,
    *,
    measurement: str | None = None,
    reference: str | None = None,
    sheet: str | None = None,
) -> PlateReads:
    """Read a plate-reader export (``.csv``/``.tsv``/``.txt`` or ``.xlsx``).

    ``measurement`` picks the signal wavelength and ``reference`` the one to
    subtract (use ``"none"`` to switch subtraction off) when a file holds
    several wavelengths.
    """
    path = Path(path)
    if not path.exists():
        raise InputError(f"reads file {path} does not exist")
    if path.is_dir():
        raise InputError(f"{path} is a folder, not a reads file")
    size = path.stat().st_size
    if size > MAX_READS_BYTES:
        raise InputError(
            f"reads file {path} is {size / 1e6:.1f} MB; a plate export is far smaller "
            f"(limit {MAX_READS_BYTES / 1e6:.0f} MB)"
        )
    if path.suffix.lower() in (".xlsx", ".xlsm"):
        rows = _excel_rows(path, sheet)
        where = f"{path.name} sheet row"
    else:
        if sheet is not None:
            raise InputError(f"--sheet only applies to Excel files, not {path.name}")
        rows = _text_rows(path)
        where = f"{path.name} line"
    return parse_rows(
        rows, source=str(path), where=where, measurement=measurement, reference=reference
    )


def parse_reads_text(
    text: str,
    *,
    source: str = "reads",
    measurement: str | None = None,
    reference: str | None = None,
) -> PlateReads:
    """Parse reader output given as text (grid or long CSV)."""
    return parse_rows(
        _split_text(text, source), source=source, where=f"{source} line",
        measurement=measurement, reference=reference,
    )


def parse_rows(
    rows: list[Row],
    *,
    source: str,
    where: str = "line",
    measurement: str | None = None,
    reference: str | None = None,
) -> PlateReads:
    """Turn table rows (from text or a sheet) into :class:`PlateReads`."""
    if not rows:
        raise InputError(f"{source} holds no values (the file is empty)")
    start = _long_start(rows)
    if start is not None:
        plate, by_wl = _parse_long(rows[start:], where)
    else:
        plate, by_wl = _parse_grids(rows, where, source)
    return _combine(plate, by_wl, source, measurement, reference)


# --- input rows -------------------------------------------------------------------------------


def _text_rows(path: Path) -> list[Row]:
    data = path.read_bytes()
    if b"\x00" in data[:8192]:
        raise InputError(
            f"reads file {path} is binary; export the reads as CSV or save the sheet as .xlsx"
        )
    for encoding in ("utf-8-sig", "cp1252"):
        # Reader software on Windows often writes cp1252 ("µ", "°"); fall back to it.
        try:
            text = data.decode(encoding)
            break
        except UnicodeDecodeError:
            continue
    else:
        raise InputError(f"reads file {path} is neither UTF-8 nor Windows-1252 text: export "
                         "it again as CSV (UTF-8)")
    return _split_text(text, str(path))


def _split_text(text: str, source: str) -> list[Row]:
    if not text.strip():
        raise InputError(f"{source} is empty")
    lines = text.lstrip("\ufeff").splitlines()
    head = [ln for ln in lines[:50] if ln.strip()]
    # Tab and semicolon first: a semicolon file uses commas as decimal marks.
    delimiter = next(
        (d for d in ("\t", ";", ",") if sum(ln.count(d) for ln in head) >= len(head)), ","
    )
    reader = csv.reader(io.StringIO("\n".join(lines)), delimiter=delimiter)
    rows: list[Row] = []
    for number, cells in enumerate(reader, start=1):
        cleaned = [c.strip() for c in cells]
        if any(cleaned):
            rows.append((number, cleaned))
    return rows


def _excel_rows(path: Path, sheet: str | None) -> list[Row]:
    try:
        import openpyxl
    except ImportError:  # pragma: no cover - optional dependency
        raise InputError(
            "reading Excel needs openpyxl: pip install 'plateflow[analysis]'"
        ) from None
    try:
        book = openpyxl.load_workbook(path, read_only=True, data_only=True)
    except Exception as exc:  # openpyxl raises many types for a corrupt file
        raise InputError(f"{path.name} is not a readable Excel workbook ({exc})") from None
    try:
        if sheet is None:
            ws = book.worksheets[0]
        elif sheet in book.sheetnames:
            ws = book[sheet]
        else:
            raise InputError(
                f"{path.name} has no sheet '{sheet}' (sheets: {', '.join(book.sheetnames)})"
            )
        rows: list[Row] = []
        for number, values in enumerate(ws.iter_rows(values_only=True), start=1):
            cells = ["" if v is None else _cell_text(v) for v in values]
            while cells and not cells[-1]:
                cells.pop()
            if any(cells):
                rows.append((number, cells))
        return rows
    finally:
        book.close()


def _cell_text(value: object) -> str:
    # repr of a float round-trips exactly; ints print without a trailing ".0".
    if isinstance(value, float):
        return repr(value)
    return str(value).strip()


# --- long format ------------------------------------------------------------------------------


def _long_start(rows: list[Row]) -> int | None:
    """Index of a long table's first row (its header, if any), or None for a grid file."""
    for index, (_, cells) in enumerate(rows[:40]):
        lowered = [c.lower() for c in cells]
        if "well" in lowered:
            return index
        if _header_columns(cells) is not None:
            return None  # a grid header comes first
    first = rows[0][1]
    if first and _WELL_RE.match(first[0]) and not _ROW_RE.match(first[0]):
        return 0
    return None


def _parse_long(rows: list[Row], where: str) -> tuple[PlateFormat, dict[str, dict[str, float]]]:
    header = [c.lower() for c in rows[0][1]]
    if "well" in header:
        well_col = header.index("well")
        value_col = next((header.index(n) for n in _VALUE_NAMES if n in header), None)
        if value_col is None:
            raise InputError(
                f"{where} {rows[0][0]}: the header names no value column "
                f"(call it one of {', '.join(_VALUE_NAMES)})"
            )
        wl_col = next((header.index(n) for n in _WAVELENGTH_NAMES if n in header), None)
        body = rows[1:]
    else:
        well_col, value_col = 0, 1
        wl_col = 2 if any(len(cells) > 2 and cells[2] for _, cells in rows) else None
        body = rows
    entries: list[tuple[int, str, str, float]] = []
    for line, cells in body:
        well = cells[well_col] if well_col < len(cells) else ""
        if not _WELL_RE.match(well):
            raise InputError(f"{where} {line}: '{well}' is not a well name (expected e.g. A1)")
        text = cells[value_col] if value_col < len(cells) else ""
        label = _wavelength_label(cells[wl_col]) if wl_col is not None and wl_col < len(cells) \
            else ""
        entries.append((line, well, label, _number(text, f"{where} {line}, well {well}")))
    if not entries:
        raise InputError(f"{where} {rows[0][0]}: a header but no well rows follow it")
    plate = PlateFormat(size=_size_for([(ln, w) for ln, w, _, _ in entries], where))
    by_wl: dict[str, dict[str, float]] = {}
    for line, well, label, value in entries:
        name = plate.normalize(well)
        values = by_wl.setdefault(label, {})
        if name in values:
            extra = f" at {label} nm" if label else ""
            raise InputError(f"{where} {line}: well {name} is listed twice{extra}")
        values[name] = value
    return plate, by_wl


def _size_for(entries: list[tuple[int, str]], where: str) -> PlateSize:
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


# --- grid format ------------------------------------------------------------------------------


def _header_columns(cells: list[str]) -> int | None:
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


def _parse_grids(
    rows: list[Row], where: str, source: str
) -> tuple[PlateFormat, dict[str, dict[str, float]]]:
    grids: list[tuple[str, int, dict[str, float], int]] = []  # label, line, values, size
    previous_end = 0
    index = 0
    while index < len(rows):
        line, cells = rows[index]
        columns = _header_columns(cells)
        if columns is None:
            index += 1
            continue
        label = _grid_label(rows, previous_end, index)
        values, size, index = _read_grid(rows, index, columns, where)
        grids.append((label, line, values, size))
        previous_end = index
    if not grids:
        stray = next((ln for ln, c in rows if c and _ROW_RE.match(c[0])), None)
        hint = (
            f" (line {stray} starts like a plate row, but no column header '1,2,...,12' "
            "precedes it)" if stray else ""
        )
        raise InputError(
            f"{source}: found neither a plate grid (header row 1..12 or 1..24, rows A-H or A-P) "
            f"nor a well,value table{hint}"
        )
    sizes = {size for *_, size in grids}
    if len(sizes) > 1:
        raise InputError(f"{source}: the grids are for different plate sizes ({sorted(sizes)})")
    by_wl: dict[str, dict[str, float]] = {}
    for label, line, values, _ in grids:
        if label in by_wl:
            if label:
                raise InputError(f"{where} {line}: a second grid for {label} nm")
            raise InputError(
                f"{where} {line}: a second grid without a wavelength label; put a line such as "
                "'450 nm' above each grid so the reference can be subtracted"
            )
        by_wl[label] = values
    return PlateFormat(size=sizes.pop()), by_wl


def _grid_label(rows: list[Row], start: int, header: int) -> str:
    """The wavelength named in the header's first cell or the lines since the last grid."""
    first = rows[header][1][0] if rows[header][1] else ""
    if label := _wavelength_label(first):
        return label
    for _, cells in reversed(rows[start:header]):
        for cell in cells:
            if label := _wavelength_label(cell):
                return label
    return ""


def _wavelength_label(text: str) -> str:
    match = _WAVELENGTH_RE.search(text or "")
    if not match:
        return ""
    value = int(match.group(1))
    # Plate readers measure 200-1000 nm; other 3-4 digit numbers (years, gains) are no label.
    return str(value) if 200 <= value <= 1000 else ""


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
        if not cells or not _ROW_RE.match(cells[0]):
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
                values[well] = _number(text, f"{where} {line}, well {well}")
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


# --- values -----------------------------------------------------------------------------------

_OVERFLOW = ("ovrflw", "overflow", "over", "sat", "saturated", "oor", ">")


def _number(text: str, where: str) -> float:
    cleaned = text.strip().replace("\u2212", "-")
    if "," in cleaned and "." not in cleaned:
        cleaned = cleaned.replace(",", ".")  # decimal comma, as European readers write
    try:
        value = float(cleaned)
    except ValueError:
        hint = ""
        if cleaned.lower().rstrip(".*").startswith(_OVERFLOW):
            hint = " (the reader marks this well as over its range: dilute or re-read it)"
        elif not cleaned:
            hint = " (the cell is empty)"
        raise InputError(f"{where}: '{text}' is not a number{hint}") from None
    if not math.isfinite(value):
        raise InputError(f"{where}: '{text}' is not a finite number")
    return value


def _combine(
    plate: PlateFormat,
    by_wl: dict[str, dict[str, float]],
    source: str,
    measurement: str | None,
    reference: str | None,
) -> PlateReads:
    labels = list(by_wl)
    if measurement is not None:
        measurement = _choose(labels, measurement, "measurement", source)
    if reference is not None and reference.lower() != "none":
        reference = _choose(labels, reference, "reference", source)
    if measurement is None:
        if reference not in (None, "none") and len(labels) == 2:
            measurement = next(lbl for lbl in labels if lbl != reference)
        elif len(labels) == 1:
            measurement = labels[0]
        elif len(labels) == 2 and all(labels):
            measurement = min(labels, key=int)
        else:
            raise InputError(
                f"{source} holds {len(labels)} wavelengths ({', '.join(labels)}): name the "
                "signal with --wavelength (and the one to subtract with --reference)"
            )
    if reference is None and len(labels) == 2 and all(labels):
        reference = next(lbl for lbl in labels if lbl != measurement)
        if int(reference) < int(measurement):
            reference = None  # only a longer wavelength is a background reference
    if reference is not None and reference.lower() == "none":
        reference = None
    if reference == measurement:
        raise InputError(f"{source}: the reference wavelength equals the measurement")
    signal = dict(by_wl[measurement])
    if reference is not None:
        ref = by_wl[reference]
        missing = sorted(set(signal) ^ set(ref), key=lambda w: plate.position(w))
        if missing:
            raise InputError(
                f"{source}: well {missing[0]} has a value at only one of {measurement} and "
                f"{reference} nm; both wavelengths need the same wells"
            )
        signal = {w: signal[w] - ref[w] for w in signal}
    if not signal:
        raise InputError(f"{source} holds no well values")
    return PlateReads(
        plate=plate, values=signal, by_wavelength=by_wl, measurement=measurement,
        reference=reference, source=source,
    )


def _choose(labels: Sequence[str], wanted: str, what: str, source: str) -> str:
    label = _wavelength_label(wanted) or wanted
    if label not in labels:
        shown = ", ".join(lbl or "(unlabelled)" for lbl in labels)
        raise InputError(f"{source} has no {what} wavelength {wanted} (it holds: {shown})")
    return label
