"""A line of a run sheet's deck map: "Reservoir 4: TMB substrate", "trough 1 = X (25 ml)  trough
2 = Y", "tube rack 1 = STD1-STD7": what each numbered reservoir or rack holds, read in any section
(out of sentence_reader.py, as it was)."""

from __future__ import annotations

import re

from plateflow.parse.context import ParseContext
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.racks import NEXT_ENTRY, rack_entries

_CONTAINER = r"(?:reservoir|trough|basin|boat)"
"""The words of a numbered reservoir on a deck map (a run sheet's "trough 2 = Conjugate")."""
RESERVOIR_WORD = gated(rf"\b(?:{_CONTAINER}|rack)", ("reservoir", "trough", "basin", "boat",
                                                     "rack"), re.I)
_RESERVOIR_LINE = lazy_re(rf"^\s*{_CONTAINER}\s+(\d{{1,2}})\s*[:=–-]\s*(.+?)\s*$", re.I)
"""A line of the deck layout: "Reservoir 3: TMB substrate", "trough 1 = Assay Diluent"."""
_MAP_ENTRY = lazy_re(rf"\b{_CONTAINER}\s+(\d{{1,2}})\s*[:=]\s*(.+?)" + NEXT_ENTRY, re.I)
"""One entry of a deck map line that holds several: "trough 1 = X (25 ml)  trough 2 = Y"; the
next entry of any kind ("tube rack 1 = ...", "; ...") ends it."""
_RACK_LINE = lazy_re(r"^\s*(?:tube\s+|sample\s+|standard\s+)?racks?\s+\d{1,2}(?:\s*-\s*\d{1,2})?"
                     r"\s*[:=]", re.I)
"""A map line that starts with a rack: "tube rack 1 = STD1-STD7 + zero standard"."""
_MAP_NOTE = lazy_re(r"(?:\s*\((?:wash|reagent|as stated:[^()]*|[\d.,]+\s*(?:ml|µl|ul|l))\))+"
                    r"\s*$", re.I)
"""The map's own notes after a name: "(wash)", "(as stated: 1:200)", its fill "(25 ml)"."""


def read_deck_map_line(ctx: ParseContext, text: str) -> bool:
    """A line of the deck map ("Reservoir 4: X (wash)", "X (as stated: 1:200)": the map's
    own notes; a run sheet's line may hold several: "trough 1 = X (25 ml)  trough 2 = Y"),
    read in any section into ``ctx``: True when ``text`` is one."""
    reservoir_line = _RESERVOIR_LINE.match(text)
    racks = rack_entries(text) if "rack" in text.lower() else {}
    if racks and (reservoir_line or _RACK_LINE.match(text)):
        ctx.racks.update(racks)  # "tube rack 1 = STD1-STD7; tube racks 2-5 = samples"
    if not reservoir_line:
        return bool(racks) and bool(_RACK_LINE.match(text))
    entries = list(_MAP_ENTRY.finditer(text)) if "=" in text or len(
        RESERVOIR_WORD.regex.findall(text)) > 1 else []  # ("Reservoir 4: X - 1:200" whole)
    for entry in entries or [reservoir_line]:
        name = _MAP_NOTE.sub("", entry.group(2))
        ctx.explicit_reservoirs[int(entry.group(1))] = name.strip(" .")
    return True

