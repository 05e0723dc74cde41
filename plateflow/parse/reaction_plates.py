"""A reaction plate whose mixtures are moved into a plate that is only read.

"Pipette the standards and samples into the PCR plate, add the reagent, heat at 95 °C for
5 min, then transfer 100 µL of each well to a clear read plate and read at 540 nm": the
reaction runs in the first plate, so its additions and waits are the plate run's steps (no
preparation, unlike a dilution plate that hands its liquids to a plate that is incubated,
washed and developed); the move is the read plate's dispense of each well's mixture.
A source is a reaction plate when the text names no preparation role for it (a brand, "PCR",
"the reaction plate") and every plate it hands liquid to does nothing but get read.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from plateflow.parse.lazy import lazy_re

_TARGET_WORK = lazy_re(
    r"\b(?:wash\w*|incubat\w*|add(?:s|ed|ing)?|dispens\w*|pipett?\w*|substrate|tmb|"
    r"stop(?:s|ped|ping)?|develop\w*|block\w*|coat\w*|seal\w*|cover\w*|leave|left|wait\w*)\b",
    re.I)
"""Work that makes a plate the assay's own: liquid added to it, a wait, a wash, a lid."""
_READ_WORK = lazy_re(r"\bread(?:s|ing)?\b|absorbance|fluorescen\w*|luminescen\w*|\d\s*nm\b",
                     re.I)


def only_read(target: str, acting: Iterable[tuple[str, str, bool]]) -> bool:
    """True when the sentences that work in ``target`` (``(text, plate key, is a move)``) read
    it and do nothing else to it."""
    texts = [text for text, key, moved in acting if key == target and not moved]
    return any(_READ_WORK.search(t) for t in texts) and not any(
        _TARGET_WORK.search(t) for t in texts)


def reaction_sources(moves: Iterable[tuple[str, str]], roles: dict[str, str],
                     acting: list[tuple[str, str, bool]]) -> set[str]:
    """The plates (keys) that hand their mixtures, by ``moves`` ``(source, target)``, only to
    plates that are read and nothing else; a plate named as a preparation plate is none."""
    moves = [(s, t) for s, t in moves if s and s != t]
    sources = {s for s, _ in moves if roles.get(s, "") in ("", "assay")}
    return {s for s in sources if all(only_read(t, acting) for src, t in moves if src == s)}


_EDGE = lazy_re(r"[,;:.!?]\s|\b(?:and|then|while|before|after)\b", re.I)
_WORD = lazy_re(r"[A-Za-z][\w-]*|\d[\w-]*")


def fresh_plate(before: str, fresh: frozenset[str], formats: frozenset[str]) -> bool:
    """The words just before a plate noun say it is another plate than the one in use: a
    ``fresh`` word among its ``formats`` words ("into a fresh flat-bottom 96-well plate")."""
    edges = list(_EDGE.finditer(before))
    words = [w.lower() for w in _WORD.findall(before[edges[-1].end():] if edges else before)]
    for index in range(len(words) - 1, max(-1, len(words) - 5), -1):
        if words[index] in fresh:
            return True
        if words[index] not in formats:
            return False
    return False
