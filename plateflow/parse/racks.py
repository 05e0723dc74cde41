"""What a run sheet's tube racks hold, and the liquid a step draws from one.

Worklists name the source of each pick-up by its rack: "tube rack 1 = STD1-STD7 + zero
standard (pos 1-8); tube racks 2-5 = samples (pos 1-40)", then "Aspirate 50 µl from tube
rack 1 pos 1-8, dispense to A1-H2", "Aspirate 50 µl from sample racks 2-5 ...".  The liquid
of such a dispense is what the rack holds (the map), else the rack's own name ("sample
racks": the samples); the rack itself is labware, never the liquid.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

NEXT_ENTRY = r"(?=\s*;|\s+[A-Za-z][\w ]{0,20}?\s+\d{1,2}(?:\s*-\s*\d{1,2})?\s*[:=]|\s*$)"
"""Where one entry of a deck map line ends: at ";", at the next "<name> <number> =" entry (a
trough's or a rack's: "trough 2 = ...", "tube rack 1 = ..."), or at the line's end."""
_RACK_ENTRY = lazy_re(
    r"\b(?:tube\s+|sample\s+|standard\s+)?racks?\s+(\d{1,2})(?:\s*(?:-|–|to)\s*(\d{1,2}))?\s*[:=]"
    r"\s*(.+?)" + NEXT_ENTRY, re.I)
"""One rack entry of a map: "tube rack 1 = STD1-STD7 (pos 1-8)", "tube racks 2-5 = samples"."""
_NOTE = lazy_re(r"\s*\((?:pos(?:ition)?s?\.?|slots?|wells?)\s*[\d\s,–-]+\)\s*$", re.I)
"""The rack's positions after its contents: "(pos 1-8)"."""
_SOURCE = lazy_re(
    r"\bfrom\s+(?:the\s+)?(?:(?P<what>sample|standard|calibrator|control)s?\s+)?(?:tube\s+)?"
    r"racks?\s+(?P<n>\d{1,2})", re.I)
"""The rack a pick-up draws from: "from tube rack 1", "from sample racks 2-5"."""


def rack_entries(text: str) -> dict[int, str]:
    """Rack number -> what it holds, for each rack entry of a map line (ranges spread)."""
    out: dict[int, str] = {}
    for entry in _RACK_ENTRY.finditer(text):
        first = int(entry.group(1))
        last = int(entry.group(2) or first)
        name = _NOTE.sub("", entry.group(3)).strip(" .,")
        if name and last - first < 24:
            for number in range(first, last + 1):
                out[number] = name
    return out


def rack_liquid(clause: str, racks: dict[int, str]) -> str:
    """The liquid a clause draws from a rack ("" when it names none)."""
    source = _SOURCE.search(clause)
    if source is None:
        return ""
    held = racks.get(int(source.group("n")))
    if held:
        return held
    what = source.group("what")
    return re.sub(r"y$", "ie", what.lower()) + "s" if what else ""
