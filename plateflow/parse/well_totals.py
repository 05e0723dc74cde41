"""A well's total volume stated beside an addition: "..., giving a final volume of 200 µL".

"Final volume" and "total volume" usually say that a reagent is made up in a tube ("bring
to a final volume of 10 mL"), so a clause with either is read as preparation.  Once the plate
work has begun, a total no larger than a well holds that follows an addition ("the reaction
is started by adding 10 µL of X, giving a final volume of 200 µL", "add 20 µL of Y to a
total volume of 120 µL per well") is what the well then contains: the addition is plate
work.  :func:`without_well_total` blanks such a remark so the preparation test does not see
it.  The same total is said after its number too ("Plate: 384-well OptiPlate, 25 µL final per
well"): :data:`FINAL_AFTER`, where it is no addition of a liquid called "final"; and a
checklist's or a methods text's header says the reaction's size alone ("clear 96-well plate,
100 µL final; reader ...", "at a final volume of 200 µL"): :func:`is_final_volume`, no step.
"""

from __future__ import annotations

import re

from plateflow.model.quantities import resolve
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantity_hits import Found
from plateflow.parse.volumes import find_volumes

WELL_CAPACITY_UL = 400.0
"""The largest total a 96-well plate's well holds (deep-well work is made up in blocks)."""

_WELL_TOTAL = lazy_re(
    r"(?:,\s*)?\b(?:(?:thus\s+)?(?:giving|yielding|making|resulting\s+in|to\s+give|to\s+yield|"
    r"for|to|in|bringing\s+(?:it|the\s+\w+)\s+to)\s+)?(?:an?\s+|the\s+)?(?:final|total)\s+"
    r"(?:well\s+|reaction\s+|assay\s+)?volume\s+(?:of\s+|is\s+|=\s*)?(?:~\s*)?"
    r"\d+(?:[.,]\d+)?\s*(?:µ|μ|u)[lL]\b(?:\s*(?:/\s*well|per\s+well|in\s+each\s+well))?", )
"""The remark: an optional linking word, "final/total volume", and a volume in µL."""


_CAPACITY = r"max(?:imum)?\b\.?|capacity\b|at\s+most\b|maximal\b|max\.?"
"""After a volume, what a well holds at most ("25 µL maximum per well", "360 µL capacity")."""
FINAL_AFTER = lazy_re(
    rf"\s*(?:\(\s*)?(?:final\b|total\b|in\s+total\b|{_CAPACITY})"
    r"(?:\s+(?:assay\s+|reaction\s+|well\s+)?(?:volume|capacity))?"
    r"(?:\s*(?:per\s+well|/\s*well|in\s+each\s+well|each))?\s*\)?\s*[.,;]?\s*$", re.I)
"""Matched right after a volume: nothing else follows but that it is the wells' final or
total volume ("25 µL final per well", "50 µl (final)")."""


def without_well_total(text: str) -> str:
    """``text`` with each well-sized total-volume remark blanked (same length)."""
    if "volume" not in text:
        return text

    def blank(match) -> str:  # noqa: ANN001 - re.Match
        volumes = find_volumes(match.group(0))
        total = resolve(volumes[-1].value) if volumes else None
        if total is None or total > WELL_CAPACITY_UL:
            return match.group(0)
        return " " * len(match.group(0))

    return _WELL_TOTAL.sub(blank, text)


_FINAL_VOLUME = lazy_re(rf"\s*(?:\(?\s*)?(?:(?:final|total|in\s+total|overall)\b|{_CAPACITY})",
                        re.I)
_FINAL_BEFORE = lazy_re(r"(?:\b(?:final|total|working|maximum|max\.?|maximal)\s+(?:\w+\s+)?"
                        r"(?:volume|capacity|fill)\s+(?:of\s+|is\s+|=\s*|:\s*)?|"
                        r"\b(?:max\.?|maximum|capacity|holds?)\s*:?\s*)(?:~\s*)?$",
                        re.I)
"""After a volume: it is the wells' total at the end ("100 µL final", "200 µL in total") or
what a well holds at most ("25 µL maximum per well", "360 µL capacity"); before it ("at a
final volume of 200 µL", "a working volume of 200 µL", "max. 190 µL", "wells hold 360 µL")."""


def is_final_volume(text: str, volume: Found) -> bool:
    """True when ``volume`` (found in ``text``) is said to be the final or total volume."""
    return bool(_FINAL_VOLUME.match(text, volume.end)
                or _FINAL_BEFORE.search(text, 0, volume.start))


_CAPACITY_AFTER = lazy_re(rf"\s*(?:\(\s*)?(?:{_CAPACITY})", re.I)
_CAPACITY_BEFORE = lazy_re(r"(?:\b(?:working|maximum|max\.?|maximal)\s+(?:well\s+)?"
                           r"(?:volume|capacity|fill)\s+(?:of\s+|is\s+|=\s*|:\s*)?|"
                           r"\b(?:max\.?|maximum|capacity)\s*:?\s*)(?:~\s*)?$", re.I)
"""Before a volume, a capacity ("max. 190 µL", "a working volume of 200 µL"); "holds 100 µL"
alone is what a well holds then ("so that every standard well holds 100 µL"), no limit."""
_PER_WELL_CONTEXT = lazy_re(r"\bwells?\b|\bplates?\b", re.I)


def stated_capacities(text: str) -> list[tuple[float, int, str]]:
    """Each well capacity the text states: (µL, its line, the words), for "25 µL maximum per
    well", "max. 190 µL per well", "a working volume of 200 µL", "wells hold 25 µL at most"
    (a line that names wells or a plate; "final" and "total" volumes, and "holds 100 µL"
    alone, are no capacity)."""
    found: list[tuple[float, int, str]] = []
    for number, line in enumerate(text.splitlines(keepends=True), 1):
        if "µ" in line or "μ" in line or "u" in line.lower():
            for volume in find_volumes(line):
                value = resolve(volume.value)
                if value is None or not _PER_WELL_CONTEXT.search(line):
                    continue
                if _CAPACITY_AFTER.match(line, volume.end) or _CAPACITY_BEFORE.search(
                        line, 0, volume.start):
                    found.append((value, number, " ".join(line.split())[:80]))
    return found
