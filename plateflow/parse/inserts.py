"""A comma-bounded insert between a step verb and its quantity, moved after the object.

Kit inserts and methods sections put a qualifier right after the verb: "Pipette, in
duplicate, 50 µL of each standard into the wells", "Add, to each well, 100 µL of conjugate",
"Dispense, using a multichannel pipette, 100 µL of TMB".  The reader takes a verb's object
from the words that follow it, so the insert stood where the liquid should be (the name
became "Pipette", or no name at all).  Written after the object, "Pipette 50 µL of each
standard into the wells, in duplicate", the same words are read as they are everywhere
else (replicates, destination, tool).  Only a step verb (``verbs.ACTIONS``, base form)
followed by ", insert, " and a number is rewritten; the insert may hold no volume of its
own and no clause mark.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_volumes
from plateflow.parse.verbs import ACTIONS

_INSERT = lazy_re(
    r"\b(?P<verb>[A-Za-z]{3,12}),[ \t]+(?P<insert>[^,;:.()\d\n][^,;:.()\n]{1,59}?),[ \t]+"
    r"(?P<rest>\d[^,;\n]*?)(?=[,;]|\.(?:\s|$)|\s+(?:and|then)\s|$)")
"""verb, insert, and the object from its number to the end of its clause."""


def _move(match: re.Match[str]) -> str:
    verb, insert, rest = match.group("verb", "insert", "rest")
    if verb.lower() not in ACTIONS or find_volumes(insert) or not find_volumes(rest[:24]):
        return match.group(0)
    return f"{verb} {rest}, {insert.strip()}"


def move_fronted_inserts(text: str) -> str:
    """``text`` with each "verb, insert, quantity ..." written "verb quantity ..., insert"."""
    return _INSERT.sub(_move, text) if text.count(",") >= 2 else text
