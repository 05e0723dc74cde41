"""A step's colon remark that maps its rows or wells to values is no part of the step.

"100 µL of 2x pNPP into rows A-H, cols 1-4: row A = 20 mM ... row H = 0 mM (buffer only)",
"50 µL standard to column 1: A1 = 1000 pg/mL, B1 = 500 pg/mL ...", "add 100 µL of the
dilutions to rows B-G: B = 1:100, C = 1:200": after the colon the text says what each row
holds, which the layout says too.  Read with the step, its equations made the clause a map
line (no step at all) or its row names the step's targets (the whole plate).
:func:`value_map_off` takes the remark off a clause that gives a volume before it.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_MAP_REMARK = lazy_re(
    r"^(?P<step>[^:=]*?\d[^:=]*?\b(?:µl|μl|ul|ml)\b[^:=]*?)\s*:\s+"
    r"(?P<map>(?:rows?\s+|columns?\s+|cols?\.?\s+|wells?\s+)?[A-P]?\d{0,2}\s*=\s*"
    r"(?:[^:]|(?<=\d):(?=\d))*)$",  # (a dilution's colon: "B = 1:100")
    re.I | re.S)
"""A step with a volume, a colon, then "<row, column or well> = <value>" to the end."""


def value_map_off(text: str) -> str:
    """``text`` less a colon remark that maps its rows or wells to values (module doc)."""
    if "=" not in text or ":" not in text:
        return text  # most sentences: two cheap tests
    found = _MAP_REMARK.match(text)
    if found is None or found.group("map").count("=") < 1:
        return text
    return found.group("step").rstrip(" ,;") + "."
