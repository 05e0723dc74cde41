"""Durations in protocol text (``20 min``, ``1-2 hours``, ``1 h 30 min``, ``overnight``), in
seconds; deadlines ("within 30 minutes") are no durations.
"""

from __future__ import annotations

import re
from functools import lru_cache

from plateflow.model.quantities import Range
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import NUMBER
from plateflow.parse.quantity_hits import (
    _HEDGE,
    _LEFT,
    _POST,
    _SEP,
    OVERNIGHT,
    Found,
    _factor,
    _range_from,
    _value,
)

# A cheap test that a clause may hold a duration; the full pattern is costly.
# (?=[...]): the first characters of the branches, so that other positions fail at once
_DURATION_HINT = gated(
    r"(?=[\dmhsno])(?:\d[\s-]*(?:s|sec|min|h|hr|hour|day|'|’|′)|minute|hour|second|night|o/n|"
    r"(?<![A-Za-z])ON\b|half)", ("minute", "hour", "second", "night", "o/n", "half"), re.I,
    probes=(r"\d[\s-]*(?:s|min|h|day|'|’|′)", r"(?<![a-z])on\b"))


# --- durations --------------------------------------------------------------------------------

_DURATION_UNIT = (
    r"(?:seconds?|secondes|secods?|seconds|secs?\.?|s|minutes?|minuts?|mintues|minuets|mins?\.?|"
    r"hours?|houres|hrs?\.?|h|days?|(?<=\d)['’](?!\s?C)|(?<=\d)′)"
)
_DURATION_RE = lazy_re(
    rf"{_LEFT}{_HEDGE}(?P<a>{NUMBER})\s*"
    rf"(?:(?P<ua>{_DURATION_UNIT})?{_SEP}(?P<b>{NUMBER})\s*)?-?(?P<unit>{_DURATION_UNIT})(?![A-Za-z])(?!\s*/\s*\w)"
    rf"{_POST}",
    re.I,
)
_HALF_RE = gated(
    r"\b(?P<n>an?|one|\d+)\s+(?:hours?\s+and\s+a\s+half|and\s+a\s+half\s+hours?)\b", ("half",),
    re.I)
_OVERNIGHT_RE = gated(r"\bover[\s-]?night\b|(?<![\w/])o/n(?![\w/])", ("over", "o/n"), re.I)
_SWITCHED = ("lid", "lids", "cover", "heater", "shaker", "shaking", "light", "lamp", "gas",
             "power", "fan", "pump")
"""What is switched or put "ON" ("lid ON", "heater ON"): its state, not overnight."""
_NOT_A_STATE = "".join(rf"(?<!(?i:{w}) )(?<!(?i:{w}): )(?<!(?i:{w})=)" for w in _SWITCHED)
_ON_RE = lazy_re(rf"(?<![A-Za-z]){_NOT_A_STATE}ON(?=\s+at\b|\s*[,.;)]|\s*$|"
                 r"\s+\d{1,2}(?:[.,]\d)?\s*[°º˚]?\s*C\b)")
"""Overnight in capitals: "ON at 4 °C", "seal, ON.", "ON 4C" (a bench card's shorthand)."""
_DEADLINE_RE = lazy_re(r"(?:within|after|every|before|of\s+use|prior\s+to|took)\s*$", re.I)
"""Words before a time that is no wait: a deadline, an interval, how long an action took
("190 µl with the 8-channel, took ~25 s": the record of a run)."""


def _duration_unit(raw: str) -> str:
    low = raw.lower().rstrip(".")
    if low in {"'", "’", "′"} or low.startswith("min"):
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


# A duration written as a clock reading with its unit: "01:30 h" (1 h 30 min), "0:45 hrs",
# "00:15 Std.", and "05:30 min" (5 min 30 s).  Without a unit it is a clock time (a time
# stamp, parse/time_stamps.py) or a ratio ("1:50"), never a duration.
_CLOCK_DURATION = lazy_re(
    r"(?<![\d:.,/])(?P<big>\d{1,2}):(?P<small>[0-5]\d)\s*(?P<unit>hours?|hrs?\.?|h|std\.?|"
    r"stunden?|heures?|horas?|minutes?|mins?\.?|min|minuten?|minutos?)(?![A-Za-zäöüéó])", re.I)


_TIMER = lazy_re(
    r"(?<![\d:.,/])(?P<h>\d{1,3}):(?P<m>[0-5]\d):(?P<s>[0-5]\d)(?![\d:]|[.,/]\d)"
    r"(?:\s*(?:h|hrs?|hh:mm:ss)\b)?", re.I)
"""A timer of hours, minutes and seconds ("Incubate 01:00:00", "shake 00:05:00"), the way
protocols.io and plate-reader programs write a step's length: a duration even without a unit
(a time of day after "at" - "at 14:30:00" - is no duration)."""
_AT_CLOCK = lazy_re(r"\b(?:at|um|à|a\s+las)\s*$", re.I)


def _clock_durations(text: str, hits: list[Found]) -> list[Found]:
    """``hits`` with the clock-style durations of ``text`` (``_CLOCK_DURATION``, ``_TIMER``)."""
    for match in _TIMER.finditer(text):
        before = text[max(0, match.start() - 12):match.start()]
        if _DEADLINE_RE.search(before) or _AT_CLOCK.search(before):
            continue
        value = float(int(match.group("h")) * 3600 + int(match.group("m")) * 60
                      + int(match.group("s")))
        hits = [h for h in hits if not (match.start() <= h.start < match.end())]
        hits.append(Found("duration", value, match.start(), match.end(), match.group(0), "s"))
    for match in _CLOCK_DURATION.finditer(text):
        if _DEADLINE_RE.search(text[max(0, match.start() - 12):match.start()]):
            continue
        big, small = int(match.group("big")), int(match.group("small"))
        minutes = match.group("unit").lower().startswith("min")
        value = float(big * 60 + small) if minutes else float(big * 3600 + small * 60)
        hits = [h for h in hits if not (match.start() <= h.start < match.end())]
        hits.append(Found("duration", value, match.start(), match.end(), match.group(0),
                          "min" if minutes else "h"))
    return hits


_HOURS_MINUTES = lazy_re(
    r"(?<![\d:.,/])(?P<h>\d{1,2})\s*(?:h|hrs?|hours?)\s*(?P<m>[0-5]\d)"
    r"(?!\d|[.,:]\d|\s*(?:[°º˚'’′%]|(?:min|mins|minutes?|s|secs?|seconds?|c|rpm|nm|[µu]l|ml|"
    r"[µu]m|mm|x|g|h|hrs?|hours?)\b))", re.I)
"""Hours with their minutes after the unit, no minute unit: "1h30" (1 h 30 min), "2 h 15",
as European lab notes write them ("1 h 30 min" is two hits, summed); "1 h 11:00" is an hour
and the clock time after it."""


def _hours_and_minutes(text: str, hits: list[Found]) -> list[Found]:
    """``hits`` with each "1h30" as one duration of hours and minutes; a time of day ("at
    11h30") is none."""
    for match in _HOURS_MINUTES.finditer(text):
        before = text[max(0, match.start() - 12):match.start()]
        if _DEADLINE_RE.search(before) or _AT_CLOCK.search(before):
            continue
        value = float(int(match.group("h")) * 3600 + int(match.group("m")) * 60)
        hits = [h for h in hits if not (match.start() <= h.start < match.end())]
        hits.append(Found("duration", value, match.start(), match.end(), match.group(0), "h"))
    return hits


_APPROX_AFTER = lazy_re(r"\s*(?:\(\s*)?(?:approx(?:imately|\.)?|ca\.|or\s+so)(?![\w])"
                       r"(?!\s*(?:\d|an?\s|one\s|two\s|half\s))", re.I)
"""A hedge written after the time: "15' (approx.)", "20 min approx.", "30 min or so" - not one
that opens the next time ("max 30 min (approximately 15-20 min ...)")."""
_BEFORE_WORD = lazy_re(r"\s*(?:before|earlier|ago|prior|in\s+advance)\b", re.I)


@lru_cache(maxsize=4096)
def _find_durations(text: str) -> tuple[Found, ...]:
    if not _DURATION_HINT.search(text) and not (":" in text and _TIMER.search(text)):
        return ()
    source = text  # (the hits of a tolerance keep the text's own words)
    if "+" in text:  # "6 h +/- 30 min": a tolerance, not "6 h or more" (same offsets)
        text = _PLUS_MINUS.sub(lambda m: "±" + " " * (len(m.group()) - 1), text)
    hits: list[Found] = []
    for match in _DURATION_RE.finditer(text):
        a = _value(match.group("a"))
        b = _value(match.group("b")) if match.group("b") else None
        if a is None or (match.group("b") and b is None):
            continue
        raw_unit = match.group("unit")
        if raw_unit.lower() in {"s", "h"} and match.group("a").lower() in {"a", "an"}:
            continue  # "a h" is no time
        if _DEADLINE_RE.search(text[max(0, match.start() - 12):match.start()]) or \
                _BEFORE_WORD.match(text[match.end():]):
            continue
        unit = _duration_unit(raw_unit)
        factor = _factor(unit, "time")
        first = (_factor(_duration_unit(match.group("ua")), "time") if match.group("ua")
                 else None)
        alts: list[float] = []
        hedge = match.group("hedge") or ""
        after = _APPROX_AFTER.match(text, match.end()) if not hedge else None
        if after and (not match.group(0).endswith(".") or "(" in after.group(0)):
            hedge = "~"  # "15' (approx.)", "20 min or so": hedged after the number
        value = _range_from("duration", match, a, b, factor, hedge,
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
    if "±" in text:
        hits = _tolerances(text, hits, source)
    if ":" in text:
        hits = _clock_durations(text, hits)
    if "h" in text or "H" in text:
        hits = _hours_and_minutes(text, hits)
    for regex in (_OVERNIGHT_RE, _ON_RE):
        if regex is _ON_RE and "ON" not in text:
            continue  # (the capitals "ON" are in every match of the case-sensitive pattern)
        for match in regex.finditer(text):
            hits.append(Found("duration", OVERNIGHT, match.start(), match.end(), match.group(0),
                              "overnight"))
    hits.sort(key=lambda h: h.start)
    return tuple(hits)


_PLUS_MINUS = lazy_re(r"\+\s?/\s?-|\+-")
_TOLERANCE_AFTER = lazy_re(r"\s*[(,;]?\s*(?:(?:tol(?:erance)?\.?|allowed)\s*:?\s*)?±\s*$|"
                           r"\s*[,;]?[^;±]{0,20}?\b(?:tol(?:erance)?\.?)\s*:?\s*\(?±?\s*$", re.I)
"""What joins a time and its tolerance: "6 h ± 30 min", "30 min (± 2 min)", "6 h, 37 C TOL
± 30 min", "60 min (tolerance ± 5 min)"."""
_BARE_NOMINAL = lazy_re(rf"(?P<a>{NUMBER})\s*±\s*$")
"""A time whose unit is its tolerance's: "60 ± 5 min"."""


def _tolerances(text: str, hits: list[Found], source: str) -> list[Found]:
    """A time with its tolerance ("6 h ± 30 min", "60 ± 5 min") is one range around it
    (5.5-6.5 h), not two waits; a LIMS writes its limits so.  ``text`` has each "+/-" as
    "±" (``source``, the words as written, gives the hits' text)."""
    out: list[Found] = []
    for hit in hits:
        last = out[-1] if out else None
        if last is not None and isinstance(last.value, float) and isinstance(hit.value, float) \
                and hit.value < last.value and _TOLERANCE_AFTER.match(text[last.end:hit.start]):
            out[-1] = Found("duration", Range(min=last.value - hit.value,
                                              max=last.value + hit.value, nominal=last.value),
                            last.start, hit.end, source[last.start:hit.end], last.unit)
            continue
        bare = _BARE_NOMINAL.search(text, 0, hit.start) if isinstance(hit.value, float) else None
        nominal = _value(bare.group("a")) if bare else None
        if bare and nominal is not None and hit.value < nominal * _factor(hit.unit, "time"):
            centre = nominal * _factor(hit.unit, "time")
            hit = Found("duration", Range(min=centre - hit.value, max=centre + hit.value,
                                          nominal=centre), bare.start(), hit.end,
                        source[bare.start():hit.end], hit.unit)
        out.append(hit)
    return out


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
