"""Repeat counts (``x4``, ``four times``, ``twice``, ``a total of 4``, ``(1/3)``) and shaking
speeds (``500 rpm``, ``400~500 rpm``) in protocol text.
"""

from __future__ import annotations

import re
from functools import lru_cache

from plateflow.model.quantities import Range
from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import NUMBER
from plateflow.parse.quantity_hits import _HEDGE, _LEFT, _SEP, Found, _range_from, _value

# --- repeats ----------------------------------------------------------------------------------

_COUNT = r"(?P<n>\d+|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve)"
_COUNT_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
                "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12}
_TIMES_AFTER = (
    r"(?=\s*(?:with|by|using|in\b|for|each|per|and|then|after|times?|total|washes|rinses|"
    r"following|according|as\b|again\b|more\b|over\b|"
    r"cycles|\(|,|\.|;|:|$|\d+\s*(?:min|s\b|sec)|\d+(?:[.,]\d+)?\s*(?:µ|μ|u|m)?[lL]\b))"
)
_STRENGTH_BEFORE = lazy_re(r"\b(?:from|to|of|into|at|the|a)\s*$", re.I)
"""Words before an "Nx" that make it a strength ("from 20x", "to 1X"), not a repeat count."""
_REPEAT_PATTERNS = [
    ("total", lazy_re(
        rf"\b(?:for\s+)?a\s+total\s+of\s+{_COUNT}(?:\s+(?:washes|times|cycles|rinses|wash\s+cycles))?",
        re.I)),
    ("total", lazy_re(  # "4 washes total", "three washes in total"
        rf"\b{_COUNT}\s+(?:washes|times|cycles|rinses|wash\s+cycles)\s*(?:in\s+)?total\b",
        re.I)),
    ("more", lazy_re(
        rf"\b{_COUNT}\s+(?:more|additional|further|extra)\s+(?:times|washes|cycles)", re.I)),
    ("range", lazy_re(
        r"\b(?P<a>\d+)\s*(?:-|–|to|or)\s*(?P<b>\d+)\s*(?:times|x\b|×|washes)", re.I)),
    ("plain", lazy_re(rf"\b{_COUNT}\s+(?:times|washes|rinses|cycles|wash\s+cycles)\b", re.I)),
    ("plain", lazy_re(
        rf"(?<![\w.:/])(?P<n>\d+)\s*(?:[xX×]|[xX]s)(?![A-Za-z0-9]){_TIMES_AFTER}")),
    ("plain", lazy_re(
        r"(?<![\w.])(?<!\d\s)(?:[xX×])\s?(?P<n>\d+)(?!\d|\.\d|\s*(?:g\b|[µμu]|mm|cm|min|s\b|sec))")),
    ("word", lazy_re(r"\b(?P<w>once|twice|thrice)\b", re.I)),
    ("unrolled", lazy_re(r"\(\s*(?P<k>\d+)\s*/\s*(?P<total>\d+)\s*\)")),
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
                if match.group(0)[-1:] in "xX×" and _STRENGTH_BEFORE.search(
                        text, max(0, match.start() - 8), match.start()):
                    continue  # "1x from 20x", "dilute 10X PBS to 1X": a strength, no count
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

_SPEED_RE = lazy_re(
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
