"""Lines named on the plate a step draws from: "2 µL of each sample from the sample plate
into the assay plate: sample column 1 -> assay columns 3 and 5, sample column 2 -> assay
columns 4 and 6".

The map names the source plate's lines by that plate's name ("sample column 1"); read as
wells of the plate being filled, columns 1 and 2 became destinations of the addition too.
:func:`without_source_lines` takes them out of the destination, leaving the wells filled.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_SOURCE_PLATE = lazy_re(r"\bfrom\s+(?:the\s+|a\s+)?(?P<name>[A-Za-z][\w-]*)\s+plate\b", re.I)
"""The plate a step draws from, by its name: "from the sample plate"."""

_LINE = r"[A-P\d]{1,2}(?:\s*(?:-|–|to|and|,|&)\s*[A-P\d]{1,2}\b)*"


def without_source_lines(destination: str, clause: str) -> str:
    """``destination`` without the lines ``clause`` names on its source plate ("sample
    column 1" when it draws "from the sample plate"); unchanged when it names no such plate."""
    source = _SOURCE_PLATE.search(clause)
    name = re.escape(source.group("name")) if source else ""
    if not name or not re.search(rf"\b{name}\s+(?:columns?|rows?)\b", destination, re.I):
        return destination
    return re.sub(rf"\b{name}\s+(?:columns?|rows?)\s+{_LINE}", " ", destination, flags=re.I)
