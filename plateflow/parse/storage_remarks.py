"""A storage remark after the step in the same sentence: "Mix gently; stable for 4 weeks at
2-8 °C", "Mix well; the solution is stable for 1 week at 4 °C", "Add 100 µL X; the rest can
be stored at -20 °C".  How long a liquid keeps, and where, is no wait of the plate: the
remark goes before the sentence is read (its temperature was read as a 4 °C incubation).
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_REMARK = lazy_re(
    r"\s*;\s*(?:(?:the|this|that|its|any)\s+)?(?:[\w-]+\s+){0,3}?"
    r"(?:(?:is|are|remains?|stays?|can\s+be|may\s+be|should\s+be)\s+)?"
    r"(?:stable|storable|stored|keeps)\b[^;]*$", re.I)
"""A clause after ";" that says how long or where a liquid keeps."""


def strip_storage_remark(text: str) -> str:
    """``text`` without a storage remark after its step ("Mix gently; stable for 4 weeks at
    2-8 °C" -> "Mix gently."); unchanged when it has none."""
    if ";" not in text:
        return text
    lower = text.lower()
    if "stab" not in lower and "stor" not in lower and "keeps" not in lower:
        return text
    match = _REMARK.search(text)
    if match is None or not text[:match.start()].strip():
        return text
    return text[:match.start()].rstrip(" ,") + "."
