"""The cells of a reader export: numbers, well names, wavelength and time labels.

Every reader shape (grid, long table, kinetic table) reads its cells through these
helpers, so a value, a wavelength and a time mean the same in all of them.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from plateflow.errors import InputError
from plateflow.regex_cache import compile as re_compile  # kept on disk

Row = tuple[int, list[str]]
"""A non-empty input row: its 1-based line (or sheet row) number and its cells."""

WELL_RE = re_compile(r"^[A-Za-z]{1,2}0*\d{1,2}$")
ROW_RE = re_compile(r"^[A-Pa-p]$")
_WAVELENGTH_RE = re_compile(r"(?<!\d)(\d{3,4})(?:\.0+)?\s*(?:nm)?(?!\d)", re.IGNORECASE)

# A clock time (h:mm:ss, or m:ss as readers print short kinetic times) ...
_CLOCK_RE = re_compile(r"(?<![\d:.])(\d{1,3}):([0-5]\d)(?::([0-5]\d(?:[.,]\d+)?))?(?![\d:])")
# ... or an amount with its unit, after a time word ("Time: 120 s", "t = 2 min").
_AMOUNT_RE = re_compile(
    r"(?<![\w.,])(\d+(?:[.,]\d+)?)\s*(hours?|hrs?|h|minutes?|mins?|min|seconds?|secs?|sec|s)"
    r"(?![a-zA-Z\u00b5])", re.IGNORECASE,
)
_TIME_WORD_RE = re_compile(r"\b(?:time|zeit|temps|tiempo|tempo|t)\b", re.IGNORECASE)
_CYCLE_RE = re_compile(
    r"\b(?:kinetic\s+read|cycle|read|reading|messung|zyklus|lecture|lectura|ciclo)"
    r"\s*(?:no\.?|nr\.?|#|number)?\s*[:=]?\s*(\d{1,4})\b", re.IGNORECASE,
)
_UNIT_SECONDS = {"h": 3600.0, "m": 60.0, "s": 1.0}
_OVERFLOW = ("ovrflw", "overflow", "over", "sat", "saturated", "oor", ">")


@dataclass
class Frame:
    """One set of well values read at one wavelength (and, in a kinetic read, one time)."""

    line: int
    values: dict[str, float]
    wavelength: str = ""
    time_s: float | None = None
    cycle: int | None = None


def number(text: str, where: str) -> float:
    """A well's value; InputError names ``where`` and says why the cell is no number."""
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


def wavelength_label(text: str) -> str:
    """The wavelength a label names ("450 nm", "Wavelength: 570"), or ''."""
    match = _WAVELENGTH_RE.search(text or "")
    if not match:
        return ""
    value = int(match.group(1))
    # Plate readers measure 200-1000 nm; other 3-4 digit numbers (years, gains) are no label.
    return str(value) if 200 <= value <= 1000 else ""


def clock_seconds(text: str) -> float | None:
    """Seconds of a clock time in ``text`` ("0:02:00", "1:30:00", "2:30" as m:ss), or None."""
    match = _CLOCK_RE.search(text or "")
    if not match:
        return None
    first, second, third = match.groups()
    if third is None:  # m:ss: kinetic exports print short times this way
        return int(first) * 60.0 + int(second)
    return int(first) * 3600.0 + int(second) * 60.0 + float(third.replace(",", "."))


def amount_seconds(text: str) -> float | None:
    """Seconds of an amount with its unit ("120 s", "2.5 min", "1 h"), or None."""
    match = _AMOUNT_RE.search(text or "")
    if not match:
        return None
    value = float(match.group(1).replace(",", "."))
    return value * _UNIT_SECONDS[match.group(2)[0].lower()]


def time_label(text: str) -> tuple[float | None, int | None, str]:
    """(seconds, read number, rest) of a label above a grid.

    A time is a clock time, or an amount with its unit next to a time word; a read
    number is "Read 3", "Cycle 3" and the like.  ``rest`` is the label without them,
    so that "Time: 600 s" is never taken for 600 nm.
    """
    text = text or ""
    seconds: float | None = None
    rest = text
    if (clock := _CLOCK_RE.search(text)) is not None:
        seconds = clock_seconds(clock.group(0))
        rest = rest.replace(clock.group(0), " ")
    elif _TIME_WORD_RE.search(text) and (amount := _AMOUNT_RE.search(text)) is not None:
        seconds = amount_seconds(amount.group(0))
        rest = rest.replace(amount.group(0), " ")
    cycle = None
    if (found := _CYCLE_RE.search(rest)) is not None:
        cycle = int(found.group(1))
        rest = rest.replace(found.group(0), " ")
    return seconds, cycle, rest


_TIME_HEADER_RE = re_compile(
    r"^\s*(?:kinetic\s+)?(time|zeit|temps|tiempo|tempo|seconds|minutes|hours)"
    r"(?:\s*[\[(/]\s*([a-z:]+)\s*[\])]?)?\s*$", re.IGNORECASE,
)
_CYCLE_HEADER_RE = re_compile(
    r"^\s*(?:kinetic\s+read|cycle|read|messung|zyklus|lecture|lectura|ciclo)"
    r"(?:\s*(?:no\.?|nr\.?|#|number))?\s*$", re.IGNORECASE,
)
_HEADER_UNITS = {"s": 1.0, "sec": 1.0, "secs": 1.0, "seconds": 1.0, "min": 60.0, "mins": 60.0,
                 "minutes": 60.0, "m": 60.0, "h": 3600.0, "hr": 3600.0, "hours": 3600.0}


def time_header(cell: str) -> tuple[bool, float | None]:
    """Whether a header cell names a time column, and its factor to seconds (None: unstated).

    "Time [s]" -> (True, 1), "Time (min)" -> (True, 60), "Time" -> (True, None),
    "minutes" -> (True, 60); "Temp. [°C]" is no time column.
    """
    match = _TIME_HEADER_RE.match(cell or "")
    if not match:
        return False, None
    word, unit = match.group(1).lower(), (match.group(2) or "").lower()
    if word in _HEADER_UNITS:
        return True, _HEADER_UNITS[word]
    return True, _HEADER_UNITS.get(unit)


def cycle_header(cell: str) -> bool:
    """Whether a header cell names a read-number column ("Cycle Nr.", "Read")."""
    return bool(_CYCLE_HEADER_RE.match(cell or ""))


def time_value(text: str, factor: float | None, where: str) -> float:
    """Seconds of one time cell: a clock time, an amount with its unit, or a number in the
    header's unit."""
    if (seconds := clock_seconds(text)) is not None:
        return seconds
    if (seconds := amount_seconds(text)) is not None:
        return seconds
    if factor is None:
        raise InputError(
            f"{where}: the time '{text}' has no unit, and the column header names none: call "
            "the column 'Time [s]' or 'Time [min]'"
        )
    value = number(text, where)
    if value < 0:
        raise InputError(f"{where}: the time '{text}' is negative")
    return value * factor
