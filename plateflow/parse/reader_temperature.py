"""The reader's temperature of a read: "read at 37 °C", "at 30 °C in the reader".

A kinetic enzyme read runs at the temperature the reader holds, so "read fluorescence at
37 °C" is part of the read (``ReadStep.temperature_c``), not an incubation and not an
unused quantity.  A temperature is the reader's when a reading word comes before it in the
clause ("read ... at 37 °C", "in a reader pre-warmed to 37 °C") or "reader" right after it
("at 30 °C in the reader"), and it is not the temperature of a stated time ("read after 30
min at 37 °C" is an incubation, then a read) or of an incubation named in between.  Room
temperature is no setting: the reader stands in the room.
"""

from __future__ import annotations

import re

from plateflow.model.quantities import Amount, Range
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_temperatures

_READING = lazy_re(r"\b(?:read\w*|measur\w*|record\w*|reader|detect\w*|monitor\w*|"
                      r"scan\w*|kinetic\w*)\b", re.I)
_READER_AFTER = lazy_re(r"^\s*(?:in|on|inside)\s+(?:the\s+|a\s+)?(?:\w+\s+)?(?:plate\s+)?"
                           r"reader\b", re.I)
_NOT_THE_READER = lazy_re(r"\b(?:incubat\w*|equilibrat\w*|leave|left|stand|keep|kept)\b",
                             re.I)
_TIME_THEN = lazy_re(r"\b\d+(?:[.,]\d+)?\s*(?:s|secs?|seconds?|mins?|minutes?|h|hrs?|hours?)"
                        r"\s*(?:,\s*)?(?:at|@)?\s*$", re.I)
_CYCLE = lazy_re(r"\b(?:every|each|intervals?|kinetic\w*|cycles?)\b", re.I)
"""A read cycle before the time: "read every 1 min for 20 min at 30 °C" is the reader's."""


def reader_temperature(clause: str) -> Amount | None:
    """The temperature the reader holds for the read of ``clause``, or None."""
    for hit in find_temperatures(clause):
        if isinstance(hit.value, Range) and hit.value.label == "room temperature":
            continue
        if _TIME_THEN.search(clause[:hit.start]) and not _CYCLE.search(clause[:hit.start]):
            continue  # "after 30 min at 37 °C": the wait's temperature
        before = clause[:hit.start]
        reading = list(_READING.finditer(before))
        if reading and not _NOT_THE_READER.search(before[reading[-1].end():]):
            return hit.value
        if _READER_AFTER.match(clause[hit.end:]):
            return hit.value
    return None
