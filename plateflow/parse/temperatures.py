"""Temperatures in protocol text (``37 °C``, ``4'C``, ``2-8 °C``, ``RT``, ``on ice``), in °C;
written ranges keep the value the robot should hold as their nominal.
"""

from __future__ import annotations

import re
from functools import lru_cache

from plateflow.model.quantities import Range, celsius, room_temperature
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import NUMBER
from plateflow.parse.quantity_hits import _HEDGE, Found, _value, hedged

# A cheap test that a clause may hold a temperature; the full patterns are costly.
_TEMPERATURE_HINT = gated(
    r"(?=[°º˚℃'′drac\di])(?:[°º˚℃]|['′]\s?C|deg|\d\s?o?C(?![a-z])|\bRT\b|r\.t\.|\brt\b|room|"
    r"ambient|\bice\b|centigrade|celsius)",
    ("°", "º", "˚", "℃", "deg", "r.t.", "room", "ambient", "centigrade", "celsius"), re.I,
    # "rt" and "ice" as whole words ("start", "twice" do not pass): the literal first, then
    # the look-behind, so that the search skips to each "rt" / "ice"
    probes=(r"['′]\s?c", r"\d\s?o?c", r"rt(?<=\brt)\b", r"ice(?<=\bice)\b"))


# --- temperatures -----------------------------------------------------------------------------

_TEMP_UNIT = (
    r"(?:[°º˚]\s?[CF]|℃|['′]\s?C|(?<=\d)oC|(?<=\d\s)oC|\s?deg(?:rees?)?\.?(?:\s?(?:C|F|celsius|"
    r"centigrade|fahrenheit))?|[°º˚]|\s?C(?![A-Za-z0-9])|"
    r"\s(?:[Cc]entigrade|[Cc]elsius)\b)"  # the scale alone: a translated kit's "25 centigrade"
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
    # (the scale's name alone too: a translated kit's "25 centigrade", "37 Celsius")
    rf"(?<![\w-])(?P<a>{NUMBER})\s+(?:degrees?(?:\s+(?:C\b|celsius|centigrade))?|"
    r"centigrade\b|celsius\b)", ("degree", "centigrade", "celsius"), re.I)
_KELVIN_RE = lazy_re(
    r"(?<![\w.#/:,])(?P<a>[23]\d\d(?:[.,]\d{1,2})?)\s?(?:K(?![\w/])"
    r"(?!\s+(?:cells?|events?|counts?|reads?|rpm|x|×)\b)|[Kk]elvin\b)")
"""A reader chamber or a physics text in kelvin ("chamber 310.15 K"), 200-399 K only: "300K cells"
or "100k x g" are counts and forces, not temperatures."""
_ICE_RE = gated(r"\bon\s+(?:melting\s+|wet\s+)?ice\b", ("ice",), re.I)
_BARE_AT_RE = lazy_re(
    # (a number word too: a voice memo's "two hours at thirty-seven")
    # (never the first of a list of numbers: "at 0.1, 0.3, 1 and 3 µM" are concentrations)
    rf"\bat\s+(\d{{1,3}}(?:\.\d)?|(?!an?\b){NUMBER})(?!\s*,\s*\d[\d.]*\s*(?:,|and\b|or\b))"
    r"(?=\s*(?:$|[,;)]|\.(?!\d)|for\b|during\b|"
    r"until\b|overnight\b|with\b|in\b|and\b|on\b|while\b))"
    # or a number that stands alone between commas: "back in the incubator, 37, overnight",
    # with words on both sides (in "0.1, 0.3, 1, 3" each number is one of a list)
    rf"|(?<=[^\d\s.],)\s*(\d{{1,2}}(?:\.\d)?|(?!an?\b){NUMBER})\s*(?=,(?!\s*\d))"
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
    hits: list[Found] = [Found("temperature", round(float(m.group("a").replace(",", ".")) - 273.15,
                                                   2), m.start(), m.end(), m.group(0), "C")
                         for m in (_KELVIN_RE.finditer(text) if "K" in text or "elvin" in text
                                   else ())]
    if not hits and not _TEMPERATURE_HINT.search(text) and not (
            bare_at and (" at " in text or "," in text)):
        return ()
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
            group = 1 if match.group(1) else 2
            number = _value(match.group(group))
            if number is not None and 0 < number <= 100:
                hits.append(Found("temperature", number, match.start(group), match.end(group),
                                  match.group(0), "C"))
    hits.sort(key=lambda h: h.start)
    return tuple(hits)


_RT_FOLLOW = lazy_re(r"\s*[(,]?\s*")


def _explicit_rt_range(text: str, end: int, hits: list[Found]) -> tuple[Range, int] | None:
    """``room temperature (18-25 °C)``: the written range, labelled room temperature."""
    follow = _RT_FOLLOW.match(text[end:])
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
