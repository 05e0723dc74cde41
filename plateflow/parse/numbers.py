"""Numbers as protocols write them: digits, decimal commas, fractions and number words.

The regular expression :data:`NUMBER` matches one written number; :func:`number_value`
turns the matched text into a float.  Kept apart from the quantity patterns so every
quantity kind (volume, time, temperature ...) reads numbers the same way.
"""

from __future__ import annotations

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import lazy_re

WORD_NUMBERS: dict[str, float] = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15,
    "twenty": 20, "thirty": 30, "forty": 40, "forty-five": 45, "fifty": 50, "sixty": 60,
    "ninety": 90, "seventy": 70, "eighty": 80, "a": 1, "an": 1, "half": 0.5, "half an": 0.5,
    "half a": 0.5,
    "one and a half": 1.5, "a half": 0.5, "another": 1,
}
"""Number words that appear before units ("two hours", "half an hour", "an hour", "another
hour")."""

for _tens, _tv in (("twenty", 20), ("thirty", 30), ("forty", 40), ("fifty", 50), ("sixty", 60),
                   ("seventy", 70), ("eighty", 80), ("ninety", 90)):
    for _ones, _ov in (("one", 1), ("two", 2), ("three", 3), ("four", 4), ("five", 5),
                       ("six", 6), ("seven", 7), ("eight", 8), ("nine", 9)):
        WORD_NUMBERS[f"{_tens}-{_ones}"] = _tv + _ov
        WORD_NUMBERS[f"{_tens} {_ones}"] = _tv + _ov
WORD_NUMBERS.update({"an hour and a half": 1.5, "one and a half": 1.5, "two and a half": 2.5})

_UNICODE_FRACTIONS = {"½": 0.5, "¼": 0.25, "¾": 0.75, "⅓": 1 / 3, "⅔": 2 / 3}

# the first letter in either case: a sentence that opens with a number writes it out with a
# capital ("Fifty microlitres were added", "Thirty minutes later"), and the volume and time
# patterns are case-sensitive (for "mL" against "ml" they need not be); a trie, because these
# patterns test the number words at every word start of every clause (parse/alternation.py)
_WORDS = trie_alternation((w for w in WORD_NUMBERS if w not in {"a", "an"}), gap=None,
                          capital_first=True)

DIGITS = r"(?:\d{1,3}(?:,\d{3})+(?!\d)|\d+(?:[.,]\d+)?|\.\d+)"
"""Digits with optional thousands separators or a decimal point/comma (``1,000``, ``0,5``)."""

NUMBER = (
    # (?=[...]): the first characters of the digit branches, so that a letter or a space
    # skips all four at once (the order of the branches, and so every match, is unchanged)
    rf"(?:(?=[\d.½¼¾⅓⅔])(?:\d+\s+\d+/\d+|\d+/\d+(?!\d)|\d*[½¼¾⅓⅔]|{DIGITS})"
    rf"|(?<![A-Za-z-])(?=[zotfsenhaZOTFSENHA])(?:{_WORDS}|an|a)(?![A-Za-z]))"
)
"""One written number: ``100``, ``1,000``, ``0.5``, ``1/2``, ``1 1/2``, ``½``, ``two``."""


_THOUSANDS = lazy_re(r"\d{1,3}(?:,\d{3})+")


def number_value(text: str) -> float:
    """The value of a number matched by :data:`NUMBER` (raises ValueError otherwise)."""
    raw = text.strip().lower()
    if raw in WORD_NUMBERS:
        return float(WORD_NUMBERS[raw])
    if raw and raw[-1] in _UNICODE_FRACTIONS:
        whole = raw[:-1].strip()
        return (float(whole) if whole else 0.0) + _UNICODE_FRACTIONS[raw[-1]]
    if "/" in raw:
        parts = raw.split()
        whole = float(parts[0]) if len(parts) == 2 else 0.0
        top, bottom = parts[-1].split("/")
        if float(bottom) == 0:
            raise ValueError(f"fraction {text!r} divides by zero")
        return whole + float(top) / float(bottom)
    if _THOUSANDS.fullmatch(raw):
        return float(raw.replace(",", ""))
    # a lone comma with other than three digits after it is a decimal comma ("0,5 ml")
    return float(raw.replace(",", "."))
