"""Numbers said aloud in hundreds or digit groups, written as digits: a voice memo's text.

A transcribed voice memo says "a hundred microliters", "two hundred and fifty µL" and "read
at four-fifty with the reference at six-fifty".  The number words the quantity patterns read
(:data:`.numbers.WORD_NUMBERS`) stop below a hundred, and a wavelength is only ever read in
digits; :func:`spoken_numbers_as_digits` writes each such number as its digits ("100
microliters", "450"), so every reader sees it.  Numbers below a hundred ("thirty-seven",
"ninety-six") are left as written.  Like :mod:`.unglue`, the text gets shorter and the later
stages point at the new text; no line break is touched.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_ONES = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
         "eight": 8, "nine": 9}
_TEENS = {"ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15,
          "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19}
_TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70,
         "eighty": 80, "ninety": 90}

_ONE = "|".join(_ONES)
_BELOW_100 = rf"(?:(?:{'|'.join(_TENS)})(?:[- ](?:{_ONE}))?|{'|'.join(_TEENS)}|{_ONE})"
_SPOKEN = lazy_re(
    # "a hundred", "two hundred and fifty", "one hundred twenty-five"
    rf"(?<![\w-])(?P<h>a|{_ONE})\s+hundred(?:\s+(?:and\s+)?(?P<rest>{_BELOW_100}))?(?![\w-])"
    # "four-fifty", "five-sixty-two", "four-twelve", "four-oh-five": digit groups
    rf"|(?<![\w-])(?P<g>{_ONE})-(?:oh-(?P<oh>{_ONE})|(?P<tail>(?:{'|'.join(_TENS)})"
    rf"(?:-(?:{_ONE}))?|{'|'.join(_TEENS)}))(?![\w-])", re.I)


def _below_100(words: str) -> int:
    value = 0
    for word in re.split(r"[- ]", words.lower()):
        value += _ONES.get(word) or _TEENS.get(word) or _TENS.get(word, 0)
    return value


def _digits(match: re.Match[str]) -> str:
    if match.group("h"):
        head = 1 if match.group("h").lower() == "a" else _ONES[match.group("h").lower()]
        return str(head * 100 + (_below_100(match.group("rest")) if match.group("rest") else 0))
    head = _ONES[match.group("g").lower()] * 100
    return str(head + _below_100(match.group("oh") or match.group("tail")))


_HINT = lazy_re(rf"hundred|-(?:oh-|{'|'.join(_TENS)}|{'|'.join(_TEENS)})", re.I)
"""The cheap test: "hundred", or a hyphen before a tens word (the full pattern tests every
word start of the text)."""


def spoken_numbers_as_digits(text: str) -> str:
    """``text`` with numbers of a hundred and more that are spelled out written as digits."""
    if not _HINT.search(text):
        return text
    return _SPOKEN.sub(_digits, text)
