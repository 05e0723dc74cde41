"""A volume whose unit is left out in speech: "wash twice with 100 of PBS", "add 100 of the
viability reagent", "column 12 just gets 50 of VGM".

A dictated protocol says the unit once ("50 microliters of virus growth medium") and then
leaves it out; the number and "of" before a liquid's name still are a volume.
:func:`elided_units_as_microlitres` writes "µL" after such a number, in a text that states
its other volumes in microlitres, where a verb of addition (or "with", "gets") stands
right before it and no count noun ("of the wells", "of the plates") follows it.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.volumes import find_volumes

_ELIDED = lazy_re(
    r"(?<![\w.])(?P<lead>(?:add|adds|added|put|pipette|dispense|with|gets?|got|receives?|"
    r"another)\s+(?:another\s+|just\s+|only\s+)?)(?P<n>[5-9]|[1-9]\d{1,3})(?=\s+of\s+"
    r"(?!(?:the\s+|your\s+)?(?:wells?|plates?|columns?|rows?|tubes?|samples?|them|these|those|"
    r"each|all|every|replicates?|times?|cycles?|washes)\b)[A-Za-z])", re.I)
"""The number (5 or more: a smaller one is a count, "add 2 of the tablets") after its verb,
and "of" with a liquid's name after it."""
_MICROLITRES = lazy_re(r"\d\s*(?:µ|μ|u)[lL]\b|\bmicrolit(?:er|re)s?\b", re.I)


def elided_units_as_microlitres(text: str) -> str:
    """``text`` with "µL" after each volume number whose unit speech left out."""
    if " of " not in text or len(_MICROLITRES.findall(text)) < 2:
        return text  # (most texts: every volume has its unit, or none is in microlitres)
    if any(v.unit.lower() == "ml" and isinstance(v.value, int | float) and v.value < 1000
           for v in find_volumes(text)):
        return text  # millilitres at the plate's scale: no single unit to assume
    return _ELIDED.sub(lambda m: f"{m.group('lead')}{m.group('n')} µL", text)


__all__ = ["elided_units_as_microlitres"]
