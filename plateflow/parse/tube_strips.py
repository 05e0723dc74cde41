"""A strip of PCR tubes is tube work: "strip" there names no strip of plate wells.

An ELISA's "strips" are the plate (strips of 8 or 12 wells in a frame), and the readers take
the word as a plate word.  A "PCR strip", an "8-strip" or "strip tubes" is a row of tubes
in a thermocycler: a reaction run there ("mixed with 50 uL starch in a PCR strip, and
strips were heated at 95 C") is bench work before the plate, and a heading "Reaction (in
0.2 mL PCR strips)" names no assay plate.  :func:`tube_strips_as_tubes` writes such a
"strip" as "tube" (same length: "strips" -> "tubes ", "strip tubes" -> "      tubes"), and,
in a text that names no strip of plate wells, every bare "strip(s)" after the first such
phrase too.  The phrases are in ``lexicon/tube_strips.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_STRIP = lazy_re(r"\bstrip(?P<s>s?)\b(?P<tube>[ \t]+tubes?\b)?", re.I)


@cache
def _phrases() -> tuple[re.Pattern[str], re.Pattern[str]]:
    data = lexicon("tube_strips.yaml")
    tubes = trie_alternation(data["tube_strips"], gap=r"[\s-]+")
    plates = trie_alternation(data["plate_strips"], gap=r"[\s-]+")
    return (re_compile(rf"(?<![\w.-])(?:{tubes})(?![\w-])", re.I),
            re_compile(rf"\b(?:{plates})\b", re.I))


def _as_tube(match: re.Match[str]) -> str:
    if match.group("tube"):  # "strip tubes": the tubes are named already
        return " " * (match.start("tube") - match.start()) + match.group("tube")
    word = match.group(0)
    tube = "tube" if word[0].islower() else "Tube"
    return (tube + "s " if match.group("s") else tube + " ")[:len(word)]


def tube_strips_as_tubes(text: str) -> str:
    """``text`` with each "strip" of a strip of tubes written as "tube" (module doc)."""
    low = text.lower()
    if "strip" not in low:
        return text
    tubes, plates = _phrases()
    first = tubes.search(text)
    if first is None:
        return text
    spans = [m.span() for m in tubes.finditer(text)]
    bare = plates.search(text) is None  # no strip of wells: a bare "strips" is tubes too
    out, last = [], 0
    for match in _STRIP.finditer(text, first.start()):
        inside = any(s <= match.start() < e for s, e in spans)
        if not inside and not bare:
            continue
        out.append(text[last:match.start()])
        out.append(_as_tube(match))
        last = match.end()
    out.append(text[last:])
    return "".join(out)
