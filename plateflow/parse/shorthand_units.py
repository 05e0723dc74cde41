"""Notebook shorthand whose numbers carry no unit, or whose count stands before the verb.

"3x wash 300", "4 x wash", "2× rinse PBS": a count before the wash verb is its repeat count
(written after the verb, "wash 3x", it already was).  Where the step's kind fixes the unit, a
bare number in the range that kind allows is read in that unit: "wash 300" is 300 µL a well
(a wash volume, 50-1000 µL); "read 450/540" and "read 450 (ref 620)" are wavelengths in nm
(230-1000 nm; the second of a slash pair is the reference); "pre-warm 10 min at 37" and
"incubate 1 h at 30" are temperatures in °C (4-95 °C, after "at" in a wait's clause).  A
number outside the range, or one the text gives a unit, is left as written.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import WORD_NUMBERS
from plateflow.parse.section_headings import is_step_shorthand
from plateflow.parse.verbs import NOUN_FOLLOWERS, clause_verb
from plateflow.parse.wash_rounds import is_wash_liquid, wash_liquid_words

_DIGIT = lazy_re(r"\d")
"""(Each rewrite below needs a digit: one C search tells whether any can apply.)"""

WASH_UL = (50.0, 1000.0)
"""The volumes a bare number after a wash verb may be (µL a well)."""
WAVELENGTH_NM = (230.0, 1000.0)
"""The wavelengths a bare number after a read verb may be (nm)."""
WAIT_C = (4.0, 95.0)
"""The temperatures a bare number after "at" in a wait's clause may be (°C)."""

_COUNT_FIRST = lazy_re(
    r"(?:^|(?<=[,;:+&]))(?P<pad>\s*)(?:then\s+|and\s+)?(?:(?P<n>\d{1,2})\s*(?:[x×]|times\b)|"
    r"[x×](?P<m>\d{1,2})|(?P<w>twice|thrice|(?:two|three|four|five|six|seven|eight|nine|ten)"
    r"\s+times))\s*(?P<verb>wash(?:es|ed)?|rinse[sd]?)\b(?P<next>\s+[A-Za-z]+)?", re.I)
"""A count right before the wash verb at the start of a line or clause: "3x wash", "4 x rinse",
"x3 wash", "5 times wash", "three times wash", "twice rinse" (a German "Dreimal waschen mit
..." read word by word)."""
_TIMES_WORDS = {"twice": 2, "thrice": 3}

_UNIT_AFTER = (r"(?!\s*(?:[µμu]\s?[lL]|m[lL]\b|n[lL]\b|[lL]\b|%|[x×]|°|'|\"|s\b|sec|min|h\b|"
               r"hr|hours?|rpm|mm|cm|g\b|[cC]\b|times|cycles|washes|nm|-?\s*wells?|[.,]\d|\d))")
_BARE_WASH_VOLUME = lazy_re(
    r"\b(?P<head>(?:wash|rins)\w*\s+(?:(?:the\s+)?(?:plates?|wells)\s+)?"
    r"(?:(?:\d{1,2}\s*[x×]|[x×]\s*\d{1,2}|\d{1,2}\s+times)\s*,?\s*)?)"
    rf"(?P<v>\d{{2,4}})(?!\d|[.,]\d){_UNIT_AFTER}", re.I)
"""A wash verb (and its count), then a number with no unit: "wash 300", "wash 3x 300 PBST"."""

_BARE_READ = lazy_re(
    # ("read it at 450": the plate as a pronoun, as a voice memo says it)
    r"\b(?P<head>(?:(?:read|measur)\w*|absorbance)\s+(?:(?:the\s+)?plates?\s+|it\s+|them\s+)?"
    r"(?:(?:at|@)\s*)?"
    r"(?:(?:OD|A|abs\.?|absorbance)\s*)?)"
    r"(?P<a>\d{3,4})(?P<pair>\s*/\s*(?P<b>\d{3,4}))?"
    rf"(?!\d|[.,]\d){_UNIT_AFTER}"
    r"(?P<ref>\s*[(,;]?\s*(?:ref\.?|reference|vs\.?)\s*(?:at\s+)?(?P<c>\d{3,4})(?!\d|[.,]\d)"
    rf"{_UNIT_AFTER}\s*\)?)?", re.I)
"""A read verb (or "absorbance"), then a wavelength or a slash pair with no unit: "read 450/540",
"read 450 (ref 620)", "Absorbance 492/620"."""

_BARE_TEMPERATURE = lazy_re(
    r"\b(?P<head>(?:incubat|pre-?warm|prewarm|warm|pre-?incubat|keep|leav|hold|equilibrat)\w*"
    r"\b[^.;,:()\n]{0,40}?\bat\s+)(?P<t>\d{1,2}(?:\.\d)?)(?![\d:/.]|\s*-\s*\d)"
    rf"{_UNIT_AFTER}(?!\s*(?:\\|deg|celsius|[º℃]))", re.I)
"""A wait verb, then "at" and a number with no unit: "pre-warm 10 min at 37", "incubate at 30
for 1 h"."""


_COUNT_LIQUID = lazy_re(
    r"(?:^|(?<=[,;]))(?P<pad>\s*)(?P<n>\d{1,2})\s*[x×]\s*(?P<vol>\d{2,4}\s*[µμu]\s?[lL]\s+)?"
    r"(?P<liquid>[A-Za-z][\w/-]*(?:\s+(?:buffer|solution))?)(?![\w/-])(?!\s*[:=])"
    r"(?P<tail>\s+\d{2,4}\s*[µμu]\s?[lL]\b)?(?P<next>\s*,\s*(?=[A-Za-z])[^,;]*)?", re.I)
"""A count, then a wash liquid, with no verb at all: "2x PBST 300 ul", "4x PBST", "3x 300 µL
TBS-T" (a notebook's wash; "2x wash buffer" is the buffer's strength), at a line's start or
after a comma ("plate out, 3x PBST"); a liquid and volume after it is the next addition
("5x PBST, TMB 100 ul/w": then add TMB)."""


@cache
def _liquid_needles() -> tuple[str, ...]:
    """The wash-liquid words a count may stand before (the gate of :data:`_COUNT_LIQUID`)."""
    return tuple(sorted(w for w in wash_liquid_words() if not w.startswith("wash")))


def _count_liquid(match: re.Match[str]) -> str:
    n = int(match.group("n"))
    liquid = match.group("liquid")
    if not 2 <= n <= 9 or not is_wash_liquid(liquid) or re.match(r"(?:wash|rins)", liquid, re.I):
        # "10x PBS", "2x wash buffer" are strengths; "3x sample" no wash; "3x wash" a verb
        return match.group(0)
    out = f"{match.group('pad')}wash {n}x {match.group('vol') or ''}with {liquid}" \
          f"{match.group('tail') or ''}"
    after = match.group("next") or ""
    if after and is_step_shorthand(after.strip(" ,")) and clause_verb(after.strip(" ,")) is None:
        return f"{out}, then add {after.strip(' ,')}"
    return out + after


def _in(value: str | None, bounds: tuple[float, float]) -> bool:
    return value is None or bounds[0] <= float(value) <= bounds[1]


def _count_first(match: re.Match[str]) -> str:
    follower = (match.group("next") or "").strip().lower()
    said = (match.group("w") or "").lower()
    n = int(match.group("n") or match.group("m") or _TIMES_WORDS.get(said) or
            WORD_NUMBERS[said.split()[0]])
    if follower in NOUN_FOLLOWERS or not 2 <= n <= 20:
        return match.group(0)  # "1x Wash Buffer", "10x wash solution": a strength, not a count
    return f"{match.group('pad')}{match.group('verb')} {n}x{match.group('next') or ''}"


def _wash_volume(match: re.Match[str]) -> str:
    if not _in(match.group("v"), WASH_UL):
        return match.group(0)
    return f"{match.group('head')}{match.group('v')} µL"


def _read_wavelengths(match: re.Match[str]) -> str:
    a, b, c = match.group("a"), match.group("b"), match.group("c")
    if not (_in(a, WAVELENGTH_NM) and _in(b, WAVELENGTH_NM) and _in(c, WAVELENGTH_NM)):
        return match.group(0)
    out = f"{match.group('head')}{a}/{b} nm" if b else f"{match.group('head')}{a} nm"
    if c:
        out += f" (reference {c} nm)"
    return out


def _wait_temperature(match: re.Match[str]) -> str:
    if not _in(match.group("t"), WAIT_C):
        return match.group(0)
    return f"{match.group('head')}{match.group('t')} °C"


def count_after_verb(text: str) -> str:
    """``text`` with a count written before the wash verb moved after it ("3x wash 300" ->
    "wash 3x 300"); any other text as it is."""
    low = text.lower()
    if ("wash" in low or "rins" in low) and ("x" in low or "×" in text or "times" in low
                                             or "twice" in low or "thrice" in low):
        return _COUNT_FIRST.sub(_count_first, text)
    return text


_SECOND_MARK = lazy_re(r'(?<=\d)["″](?![\w"])')
"""A double prime after a number: seconds ('shake 5"', 'every 30"'), as "'" is minutes."""


def seconds_marks(text: str) -> str:
    """``text`` with each double prime after a number written as seconds ('5"' -> "5 s"),
    where every '"' of the text stands after a number: a quote mark opens or closes a word."""
    if "″" not in text and text.count('"') != len(_SECOND_MARK.findall(text)):
        return text  # 'the "Tube 5" rack': quotes, not seconds
    return _SECOND_MARK.sub(" s", text)


def unitless_shorthand(text: str) -> str:
    """``text`` with a fronted wash count moved after the verb and bare wash volumes, read
    wavelengths and wait temperatures given their units (each rewrite only where its cue word
    is in the text)."""
    if not _DIGIT.search(text):  # (one C search, not a Python step per character)
        return text
    if '"' in text or "″" in text:
        text = seconds_marks(text)
    low = text.lower()
    if ("x" in low or "×" in text) and any(map(low.__contains__, _liquid_needles())):
        text = _COUNT_LIQUID.sub(_count_liquid, text)  # "3x PBST 300 ul"
        low = text.lower()
    if "wash" in low or "rins" in low:
        text = _BARE_WASH_VOLUME.sub(_wash_volume, count_after_verb(text))
    if "read" in low or "measur" in low or "absorbance" in low:
        text = _BARE_READ.sub(_read_wavelengths, text)
    if " at " in low:
        text = _BARE_TEMPERATURE.sub(_wait_temperature, text)
    return text
