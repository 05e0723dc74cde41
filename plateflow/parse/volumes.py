"""Volumes in protocol text (``100 µl``, ``0.5 mL/well``, ``5 or 25 µL``), in µL, with whether
each is per well, per something else, or the size of labware (``300 µL tips``).
"""

from __future__ import annotations

import re
from functools import lru_cache

from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import NUMBER
from plateflow.parse.quantity_hits import (
    _HEDGE,
    _LEFT,
    _POST,
    _SEP,
    Found,
    _factor,
    _range_from,
    _value,
)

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
_PER_WELL_RE = lazy_re(
    r"\s*(?:/\s*well|per\s+(?:each\s+)?well|/\s*w\b|\s*each\s+well|an?\s+well\b)", re.I)
_PER_OTHER_RE = lazy_re(
    r"\s*(?:/\s*(?!\s*well|\s*w\b)\w|per\s+(?!well|each\s+well)(?:\d+\s*)?\w|"
    r"of\s+\w+\s+per\s+\d)", re.I)


_FINAL_VOLUME_BEFORE = lazy_re(
    r"\b(?:final|total)\s+(?:well\s+)?volumes?\s*(?:is|of|=|to|becomes|will\s+be|reaches)?\s*"
    r"(?:approximately\s+|about\s+)?$", re.I)
_CAPACITY_AFTER = lazy_re(
    r"\s*(?:(?!(?:of|from|to|into|in|with|the|a|an|each|per|for|and)\b)[A-Za-z-]+\s+){0,3}?"
    r"(?:tips?|tip\s*racks?|tipracks?|tubes?|tuberacks?|vials?|flasks?|"
    r"reservoirs?|troughs?|syringes?|(?:micro)?pipettes?|pipettors?|multi-?channel|plates?\s+flat|"
    r"flat\b)\b", re.I)
_CAPACITY_BEFORE = lazy_re(
    r"(?:micropipettes?|pipettors?|(?:multi|single|8|12)-?\s?channel(?:\s+pipettes?)?|tip\s*racks?|"
    r"tipracks?|tips|\d+[- ]?well\s+(?:plates?|reservoirs?)|reservoirs?|troughs?)\s*$", re.I)
"""Volumes that size labware, not liquid: "300 µL tips", "Micropipette 20-200 µl",
"NEST 12 Well Reservoir 15 mL", "96 Well Plate 360 µL Flat"."""
_CAPACITY_WORDS = ("pip", "channel", "tip", "well", "reservoir", "trough")
"""Every _CAPACITY_BEFORE match holds one of these (a cheap test before the search)."""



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


def find_volumes(text: str) -> list[Found]:
    """Volumes in µL: ``100 µl``, ``100ul/well``, ``0.5 mL``, ``5 or 25 µL``, ``~50 µL``."""
    return list(_find_volumes(text))


@lru_cache(maxsize=4096)
def _find_volumes(text: str) -> tuple[Found, ...]:
    if not _VOLUME_RE.could_match(text):  # a cheap test first: the pattern is costly
        return ()
    hits: list[Found] = []
    for match in _VOLUME_RE.regex.finditer(text):  # (the gate above passed: not twice)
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
