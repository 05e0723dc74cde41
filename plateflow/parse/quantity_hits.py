"""What every quantity reader shares: the :class:`Found` hit, the hedge conventions, unit
factors and the value of a matched number or range.

The conventions themselves are listed in :mod:`plateflow.parse.quantities` (the module the
rest of the parser imports the ``find_*`` readers from); the readers of each kind live in
``volumes``, ``durations``, ``temperatures``, ``repeats_speeds`` and ``wavelengths``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

from plateflow.model.quantities import Range, to_unit
from plateflow.parse.numbers import number_value

OVERNIGHT = Range(min=28800, max=86400, label="overnight")
"""'overnight' when the text gives no hours: 8 h to 24 h (the benchmark's convention)."""


@dataclass
class Found:
    """One quantity found in a clause; ``value`` is in the fixed unit of its kind."""

    kind: str  # volume | duration | temperature | repeats | speed | wavelength
    value: float | Range
    start: int
    end: int
    text: str
    unit: str = ""
    hedge: str = ""
    alternatives: list[float] = field(default_factory=list)
    per: str = ""  # "well" (per well), "other" (per plate/ml/...), "" unknown
    role: str = ""  # wavelength: reference|excitation|emission; repeats: total|more|unrolled
    extra: int = 0  # repeats: index of an unrolled "(k/n)" wash


_HEDGE = (
    # grouped by first character (the order within a group kept): a position tries one group,
    # not every hedge; hedges of different first characters never compete at one position
    # (?=[...]): the first characters of the hedges, so that other positions skip them at once
    r"(?P<hedge>(?=[~≈∼≥≤arcmnu<>ARCMNU])(?:[~≈∼≥≤]|a(?:pprox\.?|pproximately|bout|round|t\s+least|\s+minimum\s+of|"
    r"t\s+most|\s+maximum\s+of)|roughly|c(?:a\.|irca|\.(?=\s?\d))|m(?:inimum\s+of|in\.\s|aximum\s+of)|"
    r"n(?:o\s+less\s+than|ot\s+less\s+than|o\s+more\s+than|ot\s+more\s+than)|>=|>|up\s+to|"
    r"<=|<))?\s*"
)
_SEP = r"\s*(?P<sep>-|–|—|−|~|∼|to|or)\s*"
_LEFT = r"(?<![\w.#/:·^,])"
_POST = r"(?P<post>\s*(?:or\s+(?:longer|more)|\+|minimum|min\.(?=\s)|or\s+until))?"

_APPROX = {"~", "≈", "∼", "approx", "approx.", "approximately", "about", "around", "roughly",
           "ca.", "circa", "c."}
_AT_LEAST = {"at least", "a minimum of", "minimum of", "min.", "no less than", "not less than",
             "≥", ">=", ">"}
_AT_MOST = {"up to", "at most", "no more than", "not more than", "a maximum of", "maximum of",
            "≤", "<=", "<"}


def hedged(kind: str, value: float, hedge: str) -> float | Range:
    """Apply the documented hedge conventions to one written value (see module doc)."""
    word = " ".join(hedge.lower().split())
    if not word:
        return value
    if word in _APPROX:
        if kind == "temperature":
            return Range(min=value - 2.0, max=value + 2.0, nominal=value)
        return Range(min=0.75 * value, max=1.5 * value, nominal=value)
    if word in _AT_LEAST:
        if kind == "temperature":
            return value
        return Range(min=value, max=2.0 * value) if value > 0 else value
    if word in _AT_MOST:
        if kind == "temperature" or value <= 0:
            return value
        return Range(min=0.0, max=value, nominal=value)
    return value


def _span_value(kind: str, low: float, high: float) -> float | Range:
    if low == high:
        return low
    if low > high:
        low, high = high, low
    return Range(min=low, max=high)


@lru_cache(maxsize=256)
def _factor(unit: str, kind: str) -> float:
    """Conversion factor of a written unit, via pint, computed once per unit."""
    return to_unit(1.0, unit, kind)


def _value(text: str) -> float | None:
    try:
        return number_value(text)
    except (ValueError, ZeroDivisionError):
        return None


def _range_from(kind: str, match: re.Match, a: float, b: float | None, factor: float,
                hedge: str, post: str, found_alts: list[float],
                first_factor: float | None = None) -> float | Range:
    """The value of a matched quantity: a range, an alternative, or a (hedged) number."""
    low = a * (first_factor if first_factor is not None else factor)
    sep = (match.group("sep") or "").lower() if "sep" in match.groupdict() else ""
    if b is not None and sep == "or":
        found_alts.extend([low, b * factor])
        return hedged(kind, low, hedge)
    if b is not None:
        return _span_value(kind, low, b * factor)
    post = (post or "").strip().lower()
    if post in {"or longer", "or more", "+", "minimum", "min."}:
        hedge = "at least"
    return hedged(kind, low, hedge)
