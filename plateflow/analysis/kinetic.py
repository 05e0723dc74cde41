"""Kinetic reads: the same plate read N times, and each well's rate taken from its time course.

Readers export a kinetic run in three shapes, and all three become frames with a time:

* one grid per read, each under a label such as ``Time 0:02:00`` or ``Read 3``
  (read numbers need the interval between reads, ``interval_s``);
* a wide table, one row per read: ``Time [s], Temp, A1, A2, ...``;
* the same table turned on its side, one row per well: ``Time [s], 0, 60, 120`` then
  ``A1, 0.10, 0.14, 0.18``.

The rate of a well is the least-squares slope of its signal over the reads inside the
rate window (all reads unless one is given), per minute.  Where a well's course is
not a straight line (the substrate runs out, the signal saturates), the analysis says
which wells and suggests a shorter window; it never picks a window by itself.
"""

from __future__ import annotations

from collections.abc import Sequence

from plateflow.analysis.reads_cells import (
    WELL_RE,
    Frame,
    Row,
    number,
    time_header,
    time_value,
    wavelength_label,
)
from plateflow.analysis.reads_long import size_for
from plateflow.errors import InputError
from plateflow.model.analysis import KineticReads
from plateflow.model.layout import PlateFormat, PlateSize

MIN_LINEAR_R_SQUARED = 0.95
"""Below this R² a well's time course is called not linear over the window."""

MIN_CHANGE_SHARE = 0.2
"""Only wells that change by at least this share of the plate's largest change are judged for
linearity: a flat blank has a low R² and nothing wrong with it."""


def find_table(rows: list[Row], where: str) -> tuple[PlateSize, list[Frame]] | None:
    """A kinetic table (wide or on its side) in ``rows``, or None when there is none."""
    for index, (_, cells) in enumerate(rows[:60]):
        time_cols = [i for i, c in enumerate(cells) if time_header(c)[0]]
        if not time_cols:
            continue
        well_cols = [i for i, c in enumerate(cells) if WELL_RE.match(c) and len(c) > 1]
        if len(well_cols) >= 2:
            return _wide(rows, index, time_cols[0], well_cols, where)
        if time_cols[0] == 0 and len(cells) >= 3:
            found = _sideways(rows, index, where)
            if found is not None:
                return found
    return None


def _label_above(rows: list[Row], index: int) -> str:
    for _, cells in reversed(rows[max(0, index - 5):index]):
        for cell in cells:
            if label := wavelength_label(cell):
                return label
    return ""


def _wide(
    rows: list[Row], header: int, time_col: int, well_cols: list[int], where: str
) -> tuple[PlateSize, list[Frame]]:
    cells = rows[header][1]
    _, factor = time_header(cells[time_col])
    wells = [(rows[header][0], cells[i]) for i in well_cols]
    size = size_for(wells, where)
    plate = PlateFormat(size=size)
    names = {i: plate.normalize(cells[i]) for i in well_cols}
    label = _label_above(rows, header)
    frames: list[Frame] = []
    for line, row in rows[header + 1:]:
        text = row[time_col] if time_col < len(row) else ""
        if not text[:1].isdigit():
            break  # the table ends; reader summaries ("Results", "Max V") may follow
        seconds = time_value(text, factor, f"{where} {line}, time")
        values = {names[i]: number(row[i], f"{where} {line}, well {names[i]}")
                  for i in well_cols if i < len(row) and row[i]}
        frames.append(Frame(line=line, values=values, wavelength=label, time_s=seconds))
    if not frames:
        raise InputError(f"{where} {rows[header][0]}: a kinetic header but no reads follow it")
    return size, frames


def _sideways(rows: list[Row], header: int, where: str) -> tuple[PlateSize, list[Frame]] | None:
    line, cells = rows[header]
    _, factor = time_header(cells[0])
    texts = [c for c in cells[1:] if c]
    times = [time_value(t, factor, f"{where} {line}, time") for t in texts]
    series: dict[str, tuple[int, list[str]]] = {}
    for row_line, row in rows[header + 1:]:
        if not row or not row[0]:
            continue
        if WELL_RE.match(row[0]) and len(row[0]) > 1:
            series[row[0]] = (row_line, row[1:1 + len(times)])
        elif series:
            break  # the wells' block has ended
    if not series:
        return None
    size = size_for([(ln, w) for w, (ln, _) in series.items()], where)
    plate = PlateFormat(size=size)
    label = _label_above(rows, header)
    frames = [Frame(line=line, values={}, wavelength=label, time_s=t) for t in times]
    for well, (row_line, values) in series.items():
        name = plate.normalize(well)
        for frame, text in zip(frames, values, strict=False):
            if text:
                frame.values[name] = number(text, f"{where} {row_line}, well {name}")
    return size, frames


def frame_times(frames: Sequence[Frame], interval_s: float | None, source: str) -> None:
    """Give every frame its time: stated, or from its read number and ``interval_s``."""
    unlabelled = [f for f in frames if f.time_s is None and f.cycle is None]
    if unlabelled:
        labelled = next(f for f in frames if f not in unlabelled)
        raise InputError(
            f"{source}: the grid at line {labelled.line} names a time or read number but the "
            f"one at line {unlabelled[0].line} does not: label every read of a kinetic export"
        )
    numbered = [f for f in frames if f.time_s is None]
    if numbered and interval_s is None:
        raise InputError(
            f"{source}: the reads are numbered (read {numbered[0].cycle}, line "
            f"{numbered[0].line}) but carry no times: give --interval, the seconds between reads"
        )
    if interval_s is not None and interval_s <= 0:
        raise InputError(f"the interval between reads must be above 0 s, not {interval_s:g}")
    for frame in numbered:
        assert frame.cycle is not None and interval_s is not None
        frame.time_s = (frame.cycle - 1) * interval_s


def kinetic_reads(
    times_s: list[float],
    series: dict[str, list[float]],
    window_min: tuple[float, float] | None,
    source: str,
) -> KineticReads:
    """Each well's rate (signal per minute) over the reads inside the window."""
    if len(set(times_s)) != len(times_s):
        raise InputError(f"{source}: two reads have the same time; each read needs its own")
    start = times_s[0]
    if window_min is None:
        window_s = (0.0, times_s[-1] - start)
    else:
        low, high = window_min
        if not 0 <= low < high:
            raise InputError(
                f"--rate-window {low:g}-{high:g}: give START-END in minutes from the first "
                "read, START below END"
            )
        window_s = (low * 60.0, high * 60.0)
    inside = [i for i, t in enumerate(times_s) if window_s[0] <= t - start <= window_s[1]]
    if len(inside) < 2:
        raise InputError(
            f"{source}: the rate window {window_s[0] / 60:g}-{window_s[1] / 60:g} min holds "
            f"{len(inside)} read(s); a rate needs at least two (reads span "
            f"{(times_s[-1] - start) / 60:g} min)"
        )
    xs = [(times_s[i] - start) / 60.0 for i in inside]
    rates: dict[str, float] = {}
    fits: dict[str, float] = {}
    for well, values in series.items():
        ys = [values[i] for i in inside]
        rates[well], fits[well] = _slope(xs, ys)
    return KineticReads(times_s=[t - start for t in times_s], series=series,
                        window_s=window_s, rates=rates, r_squared=fits)


def _slope(xs: list[float], ys: list[float]) -> tuple[float, float]:
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True))
    syy = sum((y - my) ** 2 for y in ys)
    slope = sxy / sxx
    r2 = 1.0 if syy == 0 else (sxy * sxy) / (sxx * syy)
    return slope, r2


def linearity_warnings(kinetic: KineticReads, wells: Sequence[str]) -> list[str]:
    """One line naming the used wells whose course is not straight over the window."""
    inside = [i for i, t in enumerate(kinetic.times_s)
              if kinetic.window_s[0] <= t <= kinetic.window_s[1]]
    change = {w: abs(kinetic.series[w][inside[-1]] - kinetic.series[w][inside[0]])
              for w in wells if w in kinetic.series}
    largest = max(change.values(), default=0.0)
    bent = [w for w in wells if w in change and change[w] >= MIN_CHANGE_SHARE * largest > 0
            and kinetic.r_squared[w] < MIN_LINEAR_R_SQUARED]
    if not bent:
        return []
    shown = ", ".join(f"{w} (R² {kinetic.r_squared[w]:.2f})" for w in bent[:6])
    more = f" and {len(bent) - 6} more" if len(bent) > 6 else ""
    low, high = (s / 60 for s in kinetic.window_s)
    return [
        f"the signal of {shown}{more} is not a straight line over {low:g}-{high:g} min: the "
        "rate there understates the start; give --rate-window START-END (minutes) over the "
        "early, linear reads"
    ]
