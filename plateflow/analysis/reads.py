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
from collections.abc import Sequence
from pathlib import Path

from plateflow.analysis.kinetic import find_table, frame_times, kinetic_reads
from plateflow.analysis.reads_cells import Frame, Row, wavelength_label
from plateflow.analysis.reads_grid import parse_grids
from plateflow.analysis.reads_long import long_start, parse_long
from plateflow.errors import InputError
from plateflow.model.analysis import PlateReads
from plateflow.model.layout import PlateFormat, PlateSize

MAX_READS_BYTES = 20_000_000
"""A reader export is at most a few hundred kB; anything far larger is refused."""

Window = tuple[float, float]
"""A rate window: (start, end) minutes from a kinetic read's first read."""


def read_plate(
    path: str | Path,
    *,
    measurement: str | None = None,
    reference: str | None = None,
    sheet: str | None = None,
    interval_s: float | None = None,
    rate_window: Window | None = None,
) -> PlateReads:
    """Read a plate-reader export (``.csv``/``.tsv``/``.txt`` or ``.xlsx``).

    ``measurement`` picks the signal wavelength and ``reference`` the one to
    subtract (use ``"none"`` to switch subtraction off) when a file holds
    several wavelengths.  A kinetic export (several reads of one wavelength, each
    with its time) gives each well its rate per minute over ``rate_window``
    (minutes from the first read; all reads by default); reads numbered without
    times need ``interval_s``.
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
        rows, source=str(path), where=where, measurement=measurement, reference=reference,
        interval_s=interval_s, rate_window=rate_window,
    )


def parse_reads_text(
    text: str,
    *,
    source: str = "reads",
    measurement: str | None = None,
    reference: str | None = None,
    interval_s: float | None = None,
    rate_window: Window | None = None,
) -> PlateReads:
    """Parse reader output given as text (grid, long or kinetic CSV)."""
    return parse_rows(
        _split_text(text, source), source=source, where=f"{source} line",
        measurement=measurement, reference=reference, interval_s=interval_s,
        rate_window=rate_window,
    )


def parse_rows(
    rows: list[Row],
    *,
    source: str,
    where: str = "line",
    measurement: str | None = None,
    reference: str | None = None,
    interval_s: float | None = None,
    rate_window: Window | None = None,
) -> PlateReads:
    """Turn table rows (from text or a sheet) into :class:`PlateReads`."""
    if not rows:
        raise InputError(f"{source} holds no values (the file is empty)")
    found = find_table(rows, where)
    if found is None:
        start = long_start(rows)
        found = parse_long(rows[start:], where) if start is not None else \
            parse_grids(rows, where, source)
    size, frames = found
    by_wl: dict[str, list[Frame]] = {}
    for frame in frames:
        by_wl.setdefault(frame.wavelength, []).append(frame)
    if all(len(group) == 1 for group in by_wl.values()):
        return _combine(PlateFormat(size=size), {wl: g[0].values for wl, g in by_wl.items()},
                        source, measurement, reference)
    return _kinetic(size, by_wl, source, measurement, reference, interval_s, rate_window)


def _kinetic(
    size: PlateSize,
    by_wl: dict[str, list[Frame]],
    source: str,
    measurement: str | None,
    reference: str | None,
    interval_s: float | None,
    rate_window: Window | None,
) -> PlateReads:
    """Several reads of one wavelength: a time course per well, and its rate."""
    for group in by_wl.values():
        if len(group) > 1 and all(f.time_s is None and f.cycle is None for f in group):
            if group[0].wavelength:
                raise InputError(
                    f"{source} line {group[1].line}: a second grid for {group[0].wavelength} "
                    "nm; for a kinetic read, put each read's time (e.g. 'Time 0:02:00') above "
                    "its grid"
                )
            raise InputError(
                f"{source} line {group[1].line}: a second grid without a wavelength label; put "
                "a line such as '450 nm' above each grid so the reference can be subtracted "
                "(or, for a kinetic read, a time line such as 'Time 0:02:00')"
            )
        frame_times(group, interval_s, source)
        group.sort(key=lambda f: f.time_s or 0.0)
    first = {wl: group[0].values for wl, group in by_wl.items()}
    chosen = _combine(PlateFormat(size=size), first, source, measurement, reference)
    signal = by_wl[chosen.measurement]
    times = [f.time_s or 0.0 for f in signal]
    background = by_wl[chosen.reference] if chosen.reference is not None else None
    if background is not None and [f.time_s for f in background] != times:
        raise InputError(f"{source}: the {chosen.reference} nm reads are not at the times of "
                         f"the {chosen.measurement} nm reads; subtract only matching reads")
    series: dict[str, list[float]] = {}
    for index, frame in enumerate(signal):
        for well in chosen.values:
            if well not in frame.values:
                raise InputError(f"{source} line {frame.line}: well {well} has no value in "
                                 f"the read at {times[index] / 60:g} min")
            value = frame.values[well]
            if background is not None:
                value -= background[index].values.get(well, 0.0)
            series.setdefault(well, []).append(value)
    kinetic = kinetic_reads(times, series, rate_window, source)
    return chosen.model_copy(update={"values": dict(kinetic.rates), "kinetic": kinetic,
                                     "by_wavelength": {}})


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
    label = wavelength_label(wanted) or wanted
    if label not in labels:
        shown = ", ".join(lbl or "(unlabelled)" for lbl in labels)
        raise InputError(f"{source} has no {what} wavelength {wanted} (it holds: {shown})")
    return label
