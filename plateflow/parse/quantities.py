"""Quantities in protocol text: volumes, durations, temperatures, repeats, speeds, wavelengths.

Each ``find_*`` function scans one clause and returns :class:`Found` hits (value in
the structured protocol's fixed unit, plus where in the clause it was written).
Hedged values become :class:`~plateflow.model.quantities.Range` objects by the
conventions of the benchmark format, documented in one place (:func:`hedged`):

* ``1-2 hours``, ``5~20 min``, ``2-8 °C``: a range from the first to the second value;
* ``~20 min``, ``about``/``approximately``/``around``/``ca.``: 0.75x to 1.5x with the
  written value as nominal (temperatures: ±2 °C);
* ``at least 2 h``, ``≥ 2 h``, ``2 h or longer``: from the value to twice the value;
* ``up to 30 min``, ``≤``: from 0 to the value, nominal the value;
* ``overnight`` (``O/N``, ``ON``): 8 to 24 h unless the clause states hours;
* ``RT``/``room temperature``/``ambient``: :func:`room_temperature` (20 °C nominal),
  or the range written right after it (``room temperature (18-25 °C)``);
* ``5 or 25 µL``: the first value (alternatives are reported, not averaged).

Unit conversion goes through pint (:func:`plateflow.model.quantities.to_unit`); the
factor of each written unit is computed once and cached, so the parser stays fast.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

from plateflow.model.quantities import Range, celsius, room_temperature, to_unit
from plateflow.parse.gate import gated
from plateflow.parse.numbers import NUMBER, number_value

OVERNIGHT = Range(min=28800, max=86400, label="overnight")
"""'overnight' when the text gives no hours: 8 h to 24 h (the benchmark's convention)."""


# Cheap tests that a clause may hold a quantity of a kind; the full patterns are costly.
# (?=[...]): the first characters of the branches, so that other positions fail at once
_DURATION_HINT = gated(
    r"(?=[\dmhsno])(?:\d[\s-]*(?:s|sec|min|h|hr|hour|day|'|′)|minute|hour|second|night|o/n|"
    r"(?<![A-Za-z])ON\b|half)", ("minute", "hour", "second", "night", "o/n", "half"), re.I,
    probes=(r"\d[\s-]*(?:s|min|h|day|'|′)", r"(?<![a-z])on\b"))
_TEMPERATURE_HINT = gated(
    r"(?=[°º˚℃'′dra\di])(?:[°º˚℃]|['′]\s?C|deg|\d\s?o?C(?![a-z])|\bRT\b|r\.t\.|\brt\b|room|"
    r"ambient|\bice\b)",
    ("°", "º", "˚", "℃", "deg", "r.t.", "room", "ambient"), re.I,
    # "rt" and "ice" as whole words ("start", "twice" do not pass): the literal first, then
    # the look-behind, so that the search skips to each "rt" / "ice"
    probes=(r"['′]\s?c", r"\d\s?o?c", r"rt(?<=\brt)\b", r"ice(?<=\bice)\b"))
_WAVELENGTH_HINT = re.compile(r"nm|nanomet|OD|(?<![A-Za-z])A\d|Abs|ref|corr|ex|em", re.I)


def may_hold_quantity(text: str) -> bool:
    """Cheap test: could ``text`` state a time or a temperature ("overnight", "RT", "on ice")?"""
    return bool(_DURATION_HINT.search(text) or _TEMPERATURE_HINT.search(text))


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
    r"(?P<hedge>[~≈∼≥≤]|a(?:pprox\.?|pproximately|bout|round|t\s+least|\s+minimum\s+of|"
    r"t\s+most|\s+maximum\s+of)|roughly|c(?:a\.|irca)|m(?:inimum\s+of|in\.\s|aximum\s+of)|"
    r"n(?:o\s+less\s+than|ot\s+less\s+than|o\s+more\s+than|ot\s+more\s+than)|>=|>|up\s+to|"
    r"<=|<)?\s*"
)
_SEP = r"\s*(?P<sep>-|–|—|−|~|∼|to|or)\s*"
_LEFT = r"(?<![\w.#/:·^,])"
_POST = r"(?P<post>\s*(?:or\s+(?:longer|more)|\+|minimum|min\.(?=\s)|or\s+until))?"

_APPROX = {"~", "≈", "∼", "approx", "approx.", "approximately", "about", "around", "roughly",
           "ca.", "circa"}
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


# --- volumes ----------------------------------------------------------------------------------

_VOLUME_UNIT = (
    r"(?:µ|μ|u|micro)\s?[lL](?:itres?|iters?)?|m[lL]|milli(?:litre|liter)s?|n[lL]"
    r"|(?<=\d)[lL]|(?<=\d\s)[lL]|lit(?:re|er)s?"
)
_VOLUME_RE = gated(
    rf"{_LEFT}{_HEDGE}(?P<a>{NUMBER})\s*"
    rf"(?:(?P<ua>{_VOLUME_UNIT})?{_SEP}(?P<b>{NUMBER})\s*)?-?(?P<unit>{_VOLUME_UNIT})(?![A-Za-z])(?!\s*/\s*(?:µ|μ|m)?[lL]\b)"
    rf"{_POST}", (),
    # the unit: an l after a micro, milli or nano prefix or a digit, or litre/liter ("well."
    # passes no such test)
    probes=(r"(?:[µμumn\d]|micro)\s?l(?:it(?:re|er)|(?![a-z]))|lit(?:re|er)",))
_PER_WELL_RE = re.compile(
    r"\s*(?:/\s*well|per\s+(?:each\s+)?well|/\s*w\b|\s*each\s+well|an?\s+well\b)", re.I)
_PER_OTHER_RE = re.compile(
    r"\s*(?:/\s*(?!\s*well)\w|per\s+(?!well|each\s+well)(?:\d+\s*)?\w|of\s+\w+\s+per\s+\d)", re.I
)


_FINAL_VOLUME_BEFORE = re.compile(
    r"\b(?:final|total)\s+(?:well\s+)?volumes?\s*(?:is|of|=|to|becomes|will\s+be|reaches)?\s*"
    r"(?:approximately\s+|about\s+)?$", re.I)
_CAPACITY_AFTER = re.compile(
    r"\s*(?:(?!(?:of|from|to|into|in|with|the|a|an|each|per|for|and)\b)[A-Za-z-]+\s+){0,3}?"
    r"(?:tips?|tip\s*racks?|tipracks?|tubes?|tuberacks?|vials?|flasks?|"
    r"reservoirs?|troughs?|syringes?|(?:micro)?pipettes?|pipettors?|multi-?channel|plates?\s+flat|"
    r"flat\b)\b", re.I)
_CAPACITY_BEFORE = re.compile(
    r"(?:micropipettes?|pipettors?|(?:multi|single|8|12)-?\s?channel(?:\s+pipettes?)?|tip\s*racks?|"
    r"tipracks?|tips|\d+[- ]?well\s+(?:plates?|reservoirs?)|reservoirs?|troughs?)\s*$", re.I)
"""Volumes that size labware, not liquid: "300 µL tips", "Micropipette 20-200 µl",
"NEST 12 Well Reservoir 15 mL", "96 Well Plate 360 µL Flat"."""
_CAPACITY_WORDS = ("pip", "channel", "tip", "well", "reservoir", "trough")
"""Every _CAPACITY_BEFORE match holds one of these (a cheap test before the search)."""



@lru_cache(maxsize=256)
def _factor(unit: str, kind: str) -> float:
    """Conversion factor of a written unit, via pint, computed once per unit."""
    return to_unit(1.0, unit, kind)


def _unit_name(raw: str) -> str:
    text = raw.replace(" ", "").replace("μ", "µ").replace("micro", "µ")
    low = text.lower()
    if low.startswith(("µl", "ul")):
        return "ul"
    if low.startswith(("ml", "milli")):
        return "ml"
    if low.startswith("nl"):
        return "nl"
    return "l"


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


def find_volumes(text: str) -> list[Found]:
    """Volumes in µL: ``100 µl``, ``100ul/well``, ``0.5 mL``, ``5 or 25 µL``, ``~50 µL``."""
    return list(_find_volumes(text))


@lru_cache(maxsize=4096)
def _find_volumes(text: str) -> tuple[Found, ...]:
    if not _VOLUME_RE.could_match(text):  # a cheap test first: the pattern is costly
        return ()
    hits: list[Found] = []
    for match in _VOLUME_RE.finditer(text):
        a = _value(match.group("a"))
        b = _value(match.group("b")) if match.group("b") else None
        if a is None or (match.group("b") and b is None):
            continue
        unit = _unit_name(match.group("unit"))
        factor = _factor(unit, "volume")
        first = _factor(_unit_name(match.group("ua")), "volume") if match.group("ua") else None
        alts: list[float] = []
        value = _range_from("volume", match, a, b, factor, match.group("hedge") or "",
                            match.group("post") or "", alts, first)
        if isinstance(value, float) and value <= 0:
            continue
        rest = text[match.end():match.end() + 40]
        before = text[max(0, match.start() - 30):match.start()]
        low_before = before.lower()
        # the look-behind patterns try every start in the window: test their words first
        final = ("final" in low_before or "total" in low_before) and bool(
            _FINAL_VOLUME_BEFORE.search(before)) and not re.match(
                r"\s*of\s+(?!(?:the\s+)?(?:wells?|reaction|mixture|solution)\b)[A-Za-z]", rest)
        # ("aliquot a total volume of 5 µL of the samples": the amount of a liquid added)
        per = ""
        if final:
            per = "other"  # "so the final volume is 100 µl in each well": a total, not an addition
        elif _PER_WELL_RE.match(rest):
            per = "well"
        if not final and (_PER_OTHER_RE.match(rest) or _CAPACITY_AFTER.match(rest) or (
                any(word in low_before for word in _CAPACITY_WORDS)
                and _CAPACITY_BEFORE.search(before))):
            per = "other"
        hits.append(Found("volume", value, match.start(), match.end(), match.group(0).strip(),
                          unit, (match.group("hedge") or "").strip(), alts, per))
    return tuple(hits)


# --- durations --------------------------------------------------------------------------------

_DURATION_UNIT = (
    r"(?:seconds?|secondes|secods?|seconds|secs?\.?|s|minutes?|minuts?|mintues|minuets|mins?\.?|"
    r"hours?|houres|hrs?\.?|h|days?|(?<=\d)'(?!\s?C)|(?<=\d)′)"
)
_DURATION_RE = re.compile(
    rf"{_LEFT}{_HEDGE}(?P<a>{NUMBER})\s*"
    rf"(?:(?P<ua>{_DURATION_UNIT})?{_SEP}(?P<b>{NUMBER})\s*)?-?(?P<unit>{_DURATION_UNIT})(?![A-Za-z])(?!\s*/\s*\w)"
    rf"{_POST}",
    re.I,
)
_HALF_RE = re.compile(
    r"\b(?P<n>an?|one|\d+)\s+(?:hours?\s+and\s+a\s+half|and\s+a\s+half\s+hours?)\b", re.I)
_OVERNIGHT_RE = re.compile(r"\bover[\s-]?night\b|(?<![\w/])o/n(?![\w/])", re.I)
_ON_RE = re.compile(r"(?<![A-Za-z])ON(?=\s+at\b|\s*[,.;)]|\s*$)")
_DEADLINE_RE = re.compile(r"(?:within|after|every|before|of\s+use|prior\s+to)\s*$", re.I)


def _duration_unit(raw: str) -> str:
    low = raw.lower().rstrip(".")
    if low in {"'", "′"} or low.startswith("min"):
        return "min"
    if low.startswith(("h", "hr")):
        return "h"
    if low.startswith("d"):
        return "d"
    return "s"


def find_durations(text: str) -> list[Found]:
    """Durations in seconds: ``20 min``, ``1-2 hours``, ``~20 min``, ``overnight``, ``15'``.

    A time written as a deadline ("within 30 minutes", "after 15'") is not returned.
    ``1 h 30 min`` is summed into one hit.
    """
    return list(_find_durations(text))


@lru_cache(maxsize=4096)
def _find_durations(text: str) -> tuple[Found, ...]:
    if not _DURATION_HINT.search(text):
        return ()
    hits: list[Found] = []
    for match in _DURATION_RE.finditer(text):
        a = _value(match.group("a"))
        b = _value(match.group("b")) if match.group("b") else None
        if a is None or (match.group("b") and b is None):
            continue
        raw_unit = match.group("unit")
        if raw_unit.lower() in {"s", "h"} and match.group("a").lower() in {"a", "an"}:
            continue  # "a h" is no time
        if _DEADLINE_RE.search(text[max(0, match.start() - 12):match.start()]) or re.match(
                r"\s*(?:before|earlier|ago|prior|in\s+advance)\b", text[match.end():], re.I):
            continue
        unit = _duration_unit(raw_unit)
        factor = _factor(unit, "time")
        first = (_factor(_duration_unit(match.group("ua")), "time") if match.group("ua")
                 else None)
        alts: list[float] = []
        value = _range_from("duration", match, a, b, factor, match.group("hedge") or "",
                            match.group("post") or "", alts, first)
        hits.append(Found("duration", value, match.start(), match.end(),
                          match.group(0).strip(), unit, (match.group("hedge") or "").strip(),
                          alts))
    for match in _HALF_RE.finditer(text):
        whole = 1.0 if match.group("n").lower() in {"a", "an", "one"} else float(match.group("n"))
        hits = [h for h in hits if not (match.start() <= h.start < match.end())]
        hits.append(Found("duration", (whole + 0.5) * 3600, match.start(), match.end(),
                          match.group(0), "h"))
    hits = _sum_compound(text, hits)
    for regex in (_OVERNIGHT_RE, _ON_RE):
        for match in regex.finditer(text):
            hits.append(Found("duration", OVERNIGHT, match.start(), match.end(), match.group(0),
                              "overnight"))
    hits.sort(key=lambda h: h.start)
    return tuple(hits)


def _sum_compound(text: str, hits: list[Found]) -> list[Found]:
    """Merge "1 h 30 min" (two adjacent plain hits, larger unit first) into one hit."""
    order = {"d": 3, "h": 2, "min": 1, "s": 0}
    merged: list[Found] = []
    for hit in hits:
        if merged:
            last = merged[-1]
            between = text[last.end:hit.start].strip().lower()
            if (between in {"", "and"} and isinstance(last.value, float)
                    and isinstance(hit.value, float) and order[last.unit] > order[hit.unit]
                    and not hit.hedge):
                merged[-1] = Found("duration", last.value + hit.value, last.start, hit.end,
                                   text[last.start:hit.end], hit.unit, last.hedge)
                continue
        merged.append(hit)
    return merged


def overnight_or_hours(hits: list[Found]) -> Found | None:
    """The duration a clause states: explicit hours win over "overnight" ("overnight (16-18 h)")."""
    explicit = [h for h in hits if h.unit != "overnight"]
    if explicit and any(h.unit == "overnight" for h in hits):
        return explicit[0]
    return hits[0] if hits else None


# --- temperatures -----------------------------------------------------------------------------

_TEMP_UNIT = (
    r"(?:[°º˚]\s?[CF]|℃|['′]\s?C|(?<=\d)oC|(?<=\d\s)oC|\s?deg(?:rees?)?\.?(?:\s?(?:C|F|celsius|"
    r"centigrade|fahrenheit))?|[°º˚]|\s?C(?![A-Za-z0-9]))"
)
# gated: a unit right after a number's last digit (the probe), "rt", "degree", "ice"
_TEMP_RE = gated(
    rf"(?<![\w.#/:·^,])(?P<neg>[-−](?=\d))?{_HEDGE}(?P<a>\d+(?:[.,]\d+)?)\s*"
    rf"(?:(?P<ua>{_TEMP_UNIT})?\s*(?P<sep>-|–|—|−|~|∼|to|or)\s*(?P<b>\d+(?:[.,]\d+)?)\s*)?(?P<unit>{_TEMP_UNIT})"
    rf"(?![A-Za-z])", (), probes=(r"\d\s*[°º˚℃'′ocd]",)
)
_RT_RE = gated(
    r"(?<![\w-])(?:RT|R\.T\.|r\.t\.|rt|room[\s-]+temp\w*\.?|ambient(?:\s+temp\w*)?)"
    r"(?![\w-])", ("rt", "r.t.", "room", "ambient"),
    re.I,
)
_WORD_TEMP_RE = gated(
    rf"(?<![\w-])(?P<a>{NUMBER})\s+degrees?(?:\s+(?:C\b|celsius|centigrade))?", ("degree",),
    re.I)
_ICE_RE = gated(r"\bon\s+(?:melting\s+|wet\s+)?ice\b", ("ice",), re.I)
_BARE_AT_RE = re.compile(
    r"\bat\s+(\d{1,3}(?:\.\d)?)(?=\s*(?:$|[,;)]|\.(?!\d)|for\b|during\b|until\b|overnight\b|"
    r"with\b|in\b|and\b|on\b|while\b))"
)


COLD_STORAGE = (2.0, 8.0, 4.0)
"""'2-8 °C' is refrigerator temperature: the robot keeps 4 °C, the usual set point."""


def _temperature_span(low: float, high: float) -> float | Range:
    """A written range ("2-8 °C", "20-25 °C") with the value the robot should hold.

    The nominal is the refrigerator set point for 2-8 °C and the midpoint otherwise,
    so the robot never runs at the edge of what the text allows.
    """
    if low == high:
        return low
    low, high = min(low, high), max(low, high)
    cold_low, cold_high, cold_nominal = COLD_STORAGE
    nominal = cold_nominal if (low, high) == (cold_low, cold_high) else (low + high) / 2.0
    return Range(min=low, max=high, nominal=nominal)


def find_temperatures(text: str, bare_at: bool = False) -> list[Found]:
    """Temperatures in °C: ``37 °C``, ``4'C``, ``4ºC``, ``2-8 °C``, ``37 deg C``, ``RT``.

    With ``bare_at`` (incubation clauses) a number after "at" with no unit
    (``incubate at 37 for 1 h``) is read as °C.
    """
    return list(_find_temperatures(text, bare_at))


@lru_cache(maxsize=4096)
def _find_temperatures(text: str, bare_at: bool = False) -> tuple[Found, ...]:
    if not _TEMPERATURE_HINT.search(text) and not (bare_at and " at " in text):
        return ()
    hits: list[Found] = []
    for match in _TEMP_RE.finditer(text):
        unit_text = (match.group("unit") or "").strip().lower()
        if unit_text == "c" and not re.search(r"\d\s?C$", match.group(0)):
            continue
        fahrenheit = unit_text.endswith(("f", "fahrenheit"))
        a = float(match.group("a").replace(",", "."))
        if match.group("neg"):
            a = -a
        b = float(match.group("b").replace(",", ".")) if match.group("b") else None
        if fahrenheit:
            a = celsius(a, "F")
            b = celsius(b, "F") if b is not None else None
        sep = (match.group("sep") or "").lower()
        alts: list[float] = []
        if b is not None and sep == "or":
            alts = [a, b]
            value: float | Range = a
        elif b is not None:
            value = _temperature_span(a, b)
        else:
            value = hedged("temperature", a, match.group("hedge") or "")
        # a stated temperature is kept whatever its value ("incubate at 500 °C"): the
        # compiler's module limits refuse it with a message that names it (issue 15)
        hits.append(Found("temperature", value, match.start(), match.end(),
                          match.group(0).strip(), "C", (match.group("hedge") or "").strip(),
                          alts))
    for match in _RT_RE.finditer(text):
        if match.group(0) == "rt" and not re.search(r"\d\s*(?:h|min|hr)\b.{0,12}$",
                                                    text[:match.start()], re.I):
            # lower-case "rt" only counts right after a time ("1 h rt")
            continue
        value = room_temperature()
        end = match.end()
        written = _explicit_rt_range(text, match.end(), hits)
        if written is not None:
            value, end = written
        hits.append(Found("temperature", value, match.start(), end, text[match.start():end],
                          "C"))
    for match in _WORD_TEMP_RE.finditer(text):
        if match.group("a")[0].isdigit() or any(h.start <= match.start() < h.end for h in hits):
            continue
        word = _value(match.group("a"))
        if word is not None and 0 < word <= 100 and match.group("a").lower() not in {"a", "an"}:
            hits.append(Found("temperature", float(word), match.start(), match.end(),
                              match.group(0), "C"))
    for match in _ICE_RE.finditer(text):
        hits.append(Found("temperature", Range(min=0, max=4, nominal=4, label="on ice"),
                          match.start(), match.end(), match.group(0), "C"))
    if bare_at and not hits:
        for match in _BARE_AT_RE.finditer(text):
            number = float(match.group(1))
            if 0 < number <= 100:
                hits.append(Found("temperature", number, match.start(1), match.end(1),
                                  match.group(0), "C"))
    hits.sort(key=lambda h: h.start)
    return tuple(hits)


def _explicit_rt_range(text: str, end: int, hits: list[Found]) -> tuple[Range, int] | None:
    """``room temperature (18-25 °C)``: the written range, labelled room temperature."""
    follow = re.match(r"\s*[(,]?\s*", text[end:])
    if follow is None:
        return None
    start = end + follow.end()
    for hit in hits:
        if hit.start == start and isinstance(hit.value, Range):
            low, high = hit.value.min, hit.value.max
            if low >= 10 and high <= 35:
                hits.remove(hit)
                nominal = min(max(20.0, low), high)
                closing = re.match(r"\s*\)?", text[hit.end:])
                stop = hit.end + (closing.end() if closing else 0)
                return Range(min=low, max=high, nominal=nominal, label="room temperature"), stop
    return None


# --- repeats ----------------------------------------------------------------------------------

_COUNT = r"(?P<n>\d+|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve)"
_COUNT_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
                "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12}
_TIMES_AFTER = (
    r"(?=\s*(?:with|by|using|in\b|for|each|per|and|then|after|times?|total|washes|rinses|"
    r"following|according|as\b|"
    r"cycles|\(|,|\.|;|:|$|\d+\s*(?:min|s\b|sec)|\d+(?:[.,]\d+)?\s*(?:µ|μ|u|m)?[lL]\b))"
)
_REPEAT_PATTERNS = [
    ("total", re.compile(
        rf"\b(?:for\s+)?a\s+total\s+of\s+{_COUNT}(?:\s+(?:washes|times|cycles|rinses|wash\s+cycles))?",
        re.I)),
    ("total", re.compile(  # "4 washes total", "three washes in total"
        rf"\b{_COUNT}\s+(?:washes|times|cycles|rinses|wash\s+cycles)\s*(?:in\s+)?total\b",
        re.I)),
    ("more", re.compile(
        rf"\b{_COUNT}\s+(?:more|additional|further|extra)\s+(?:times|washes|cycles)", re.I)),
    ("range", re.compile(
        r"\b(?P<a>\d+)\s*(?:-|–|to|or)\s*(?P<b>\d+)\s*(?:times|x\b|×|washes)", re.I)),
    ("plain", re.compile(rf"\b{_COUNT}\s+(?:times|washes|rinses|cycles|wash\s+cycles)\b", re.I)),
    ("plain", re.compile(
        rf"(?<![\w.:/])(?P<n>\d+)\s*(?:[xX×]|[xX]s)(?![A-Za-z0-9]){_TIMES_AFTER}")),
    ("plain", re.compile(
        r"(?<![\w.])(?<!\d\s)(?:[xX×])\s?(?P<n>\d+)(?!\d|\.\d|\s*(?:g\b|[µμu]|mm|cm|min|s\b|sec))")),
    ("word", re.compile(r"\b(?P<w>once|twice|thrice)\b", re.I)),
    ("unrolled", re.compile(r"\(\s*(?P<k>\d+)\s*/\s*(?P<total>\d+)\s*\)")),
]


def find_repeats(text: str) -> list[Found]:
    """Repeat counts: ``x4``, ``4×``, ``4 times``, ``four times``, ``twice``, ``3 to 5 times``,
    ``three more times for a total of four`` (role ``total``/``more``), ``(1/3)`` (``unrolled``).
    """
    return list(_find_repeats(text))


@lru_cache(maxsize=4096)
def _find_repeats(text: str) -> tuple[Found, ...]:
    hits: list[Found] = []
    taken: list[tuple[int, int]] = []
    for role, regex in _REPEAT_PATTERNS:
        for match in regex.finditer(text):
            if any(s < match.end() and match.start() < e for s, e in taken):
                continue
            extra = 0
            if role == "range":
                low, high = int(match.group("a")), int(match.group("b"))
                if not 0 < low < high <= 50:
                    continue
                value: float | Range = Range(min=low, max=high)
                role_name = "plain"
            elif role == "word":
                value = float({"once": 1, "twice": 2, "thrice": 3}[match.group("w").lower()])
                role_name = "plain"
            elif role == "unrolled":
                k, total = int(match.group("k")), int(match.group("total"))
                if not 1 <= k <= total <= 50:
                    continue
                value, role_name, extra = float(total), "unrolled", k
            else:
                raw = match.group("n").lower()
                value = float(_COUNT_WORDS.get(raw) or int(raw))
                role_name = role
                if not 0 < value <= 50:
                    continue
            taken.append((match.start(), match.end()))
            hits.append(Found("repeats", value, match.start(), match.end(), match.group(0),
                              role=role_name, extra=extra))
    hits.sort(key=lambda h: h.start)
    return tuple(hits)


# --- speeds -----------------------------------------------------------------------------------

_SPEED_RE = re.compile(
    rf"{_LEFT}{_HEDGE}(?P<a>{NUMBER})\s*(?:{_SEP}(?P<b>{NUMBER})\s*)?"
    r"(?P<unit>rpm|r\.p\.m\.?|rev(?:olutions)?\s*/\s*min|revolutions\s+per\s+minute|r/min)"
    r"(?![A-Za-z])",
    re.I,
)


def find_speeds(text: str) -> list[Found]:
    """Shaking speeds in rpm: ``500 rpm``, ``400~500 rpm``, ``700-900 rpm``."""
    return list(_find_speeds(text))


@lru_cache(maxsize=4096)
def _find_speeds(text: str) -> tuple[Found, ...]:
    if "rpm" not in text.lower() and "/min" not in text and "r.p.m" not in text.lower() \
            and "revolutions" not in text.lower():
        return ()
    hits = []
    for match in _SPEED_RE.finditer(text):
        a = _value(match.group("a"))
        b = _value(match.group("b")) if match.group("b") else None
        if a is None or (match.group("b") and b is None):
            continue
        alts: list[float] = []
        value = _range_from("speed", match, a, b, 1.0, match.group("hedge") or "", "", alts)
        hits.append(Found("speed", value, match.start(), match.end(), match.group(0).strip(),
                          "rpm", (match.group("hedge") or "").strip(), alts))
    return tuple(hits)


# --- wavelengths ------------------------------------------------------------------------------

_WL = r"\d{3}(?:\.\d+)?"
_WL_LIST_RE = re.compile(
    rf"(?<![\w.])(?P<list>{_WL}(?:\s*(?:nm)?\s*(?:,|/|and|or|&|\+|-|–)\s*{_WL})*)"
    r"(?:\s*±\s*\d{1,2})?\s*"
    r"(?:nm|nanomet(?:er|re)s?)(?![A-Za-z])"
)
_WL_OD_RE = re.compile(
    r"(?<![A-Za-z])(?:(?:OD|Abs\.?)\s?|A)(?P<n>\d{3})(?!\d|\.\d)"
    r"(?!\s*(?:[µμumn]?[lL]\b|%|[mµu]g\b))"
)
_ROLE_BEFORE = [
    ("excitation", re.compile(
        r"(?:excitation|ex\.?|λ\s?ex|exc\.?)\s*(?:wavelength)?\s*(?:at|of|=|:)?\s*$", re.I)),
    ("emission", re.compile(
        r"(?:emission|em\.?|λ\s?em)\s*(?:wavelength)?\s*(?:at|of|=|:)?\s*$", re.I)),
    ("reference", re.compile(
        r"(?:reference|ref\.?|correction|corrected|background|blank|subtract(?:ed|ing)?|minus|"
        r"differential|second(?:ary)?\s+wavelength|dual\s+wavelength\s+of\s+\d+\s*(?:nm)?\s*and)"
        r"[\w\s]{0,18}?(?:at|of|=|:|with|to)?\s*(?:\(|\s)*$", re.I)),
]
_ROLE_AFTER = re.compile(r"^\s*(?:nm)?\s*\(?\s*(?:as\s+)?(?:reference|ref\b|correction|background)",
                         re.I)
_BARE_REF_RE = re.compile(r"\b(?:ref(?:erence)?|correction|corr\.?)\s*(?:at\s*|:\s*|=\s*)?"
                          r"(?P<n>\d{3})"
                          r"(?![\d.])", re.I)
_EXEM_RE = re.compile(r"(?:ex(?:citation)?\s*/\s*em(?:ission)?)\s*[:=]?\s*(?P<a>\d{3})\s*"
                      r"(?:nm)?\s*/"
                      r"\s*(?P<b>\d{3})", re.I)

_BARE_ROLE_RE = re.compile(
    r"(?<![A-Za-z])(?P<role>excitation|emission|exc|ex|em|λ\s?ex|λ\s?em)\.?\s*"
    r"(?:wavelength\s*)?(?:at|of|=|:)?\s*(?P<n>\d{3})(?!\d|\.\d|\s*(?:[µμumn]?[lL]\b|%|[mµu]g\b|"
    r"s\b|sec|min|h\b|°|rpm|x\b|nm\s*/))", re.I)
"""A fluorescence wavelength with no unit, named by its role: "ex 560 / em 590",
"excitation 544, emission 590" (a reader's settings, always in nm)."""


def find_wavelengths(text: str) -> list[Found]:
    """Wavelengths in nm with their role: ``450 nm``, ``A410``, ``OD450``, ``450 and 590 nm``,
    ``450 nm, correction at 570 nm``, ``(620 nm correction)``, ``Ex/Em 485/535 nm``."""
    return list(_find_wavelengths(text))


@lru_cache(maxsize=4096)
def _find_wavelengths(text: str) -> tuple[Found, ...]:
    if not _WAVELENGTH_HINT.search(text):
        return ()
    hits: list[Found] = []
    for match in _EXEM_RE.finditer(text):
        for name, role in (("a", "excitation"), ("b", "emission")):
            value = float(match.group(name))
            hits.append(Found("wavelength", value, match.start(name), match.end(name),
                              match.group(name), "nm", role=role))
    for match in _BARE_ROLE_RE.finditer(text):
        value = float(match.group("n"))
        if 200 <= value <= 1000 and not any(h.start <= match.start("n") < h.end for h in hits):
            role = "emission" if match.group("role").lower().lstrip("λ ").startswith("em") \
                else "excitation"
            hits.append(Found("wavelength", value, match.start("n"), match.end("n"),
                              match.group("n"), "nm", role=role))
    seen = {(h.start, h.end) for h in hits}
    for match in _WL_LIST_RE.finditer(text):
        for number in re.finditer(_WL, match.group("list")):
            start = match.start("list") + number.start()
            end = match.start("list") + number.end()
            if any(s <= start < e for s, e in seen):
                continue
            value = float(number.group(0))
            if 200 <= value <= 1000:
                hits.append(Found("wavelength", value, start, end, number.group(0), "nm"))
    for match in _WL_OD_RE.finditer(text):
        start, end = match.start("n"), match.end("n")
        if any(h.start <= start < h.end for h in hits):
            continue
        value = float(match.group("n"))
        if 200 <= value <= 1000:
            hits.append(Found("wavelength", value, start, end, match.group(0), "nm"))
    for match in _BARE_REF_RE.finditer(text):
        start, end = match.start("n"), match.end("n")
        value = float(match.group("n"))
        if 200 <= value <= 1000 and not any(h.start <= start < h.end for h in hits):
            hits.append(Found("wavelength", value, start, end, match.group("n"), "nm",
                              role="reference"))
    hits.sort(key=lambda h: h.start)
    for hit in hits:
        if hit.role:
            continue
        before = text[max(0, hit.start - 40):hit.start]
        for role, regex in _ROLE_BEFORE:
            if regex.search(before):
                hit.role = role
                break
        if not hit.role and _ROLE_AFTER.match(text[hit.end:hit.end + 30]):
            hit.role = "reference"
    return tuple(hits)
