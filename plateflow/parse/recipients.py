"""Wells as the subject of an addition: "the NSB wells get 25 µL assay diluent", "blank wells
receive 100 µL of buffer", "columns 11-12 are given 50 µL diluent" say the same as "Add 25 µL
assay diluent to the NSB wells": the wells receive, the liquid is the object.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_volumes

_RECIPIENT = lazy_re(
    r"^(?:the\s+)?(?P<group>(?:[\w/+-]+\s+){0,3}?(?:wells?|rows?\s+\w+(?:\s*[-–]\s*\w+)?|"
    r"columns?\s+\d+(?:\s*[-–,]\s*\d+)*))\s+"
    r"(?:get|gets|receive|receives|are\s+given|is\s+given|take|takes)\s+"
    r"(?P<what>(?:\d[\d.,]*|an?\s+)\s*[^;]*?)\s*(?P<end>[.;]?)\s*$", re.I)
"""The receiving wells, the verb of receiving, and what they get (a quantity first)."""


_VERBS = (" get", " receive", " given", " take")


def recipient_first(text: str) -> str:
    """``text`` as "Add <what> to the <wells>." when wells are its subject (else unchanged)."""
    if not any(map(text.__contains__, _VERBS)):
        return text  # (the verbs first: rarer than the well words; map: no frame per verb)
    lower = text.lower()
    if "well" not in lower and "row" not in lower and "column" not in lower:
        return text
    if ";" in text:  # "25 µL samples into wells; NSB wells get 25 µL diluent": per clause
        return "; ".join(recipient_first(piece.strip()) for piece in text.split(";"))
    match = _RECIPIENT.match(text.strip())
    if match is None or not find_volumes(match.group("what")):
        return text  # ("each well gets 2 h at RT", "rows A-H get 3 washes": no liquid given)
    return f"Add {match.group('what')} to the {match.group('group')}{match.group('end') or '.'}"
