"""A volume taken up with the pipette and then added: one dispense, not an emptying.

"Pour the cells into the reservoir, take up 100 µL/well with the multichannel and add to
the wells", "draw 50 µL per well into the repeater and dispense into the plate": the first
clause says how much the pipette takes up, the second where it goes.  The volume belongs
to the dispense; nothing leaves the wells.  A take-up that names wells as its source
("remove 50 µL from each well and add to the next well") is a transfer, and a second
clause with its own volume ("aspirate 100 µL and add 100 µL fresh medium") is an
emptying and a refill; neither is a pick-up.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_volumes
from plateflow.parse.verbs import clause_verb

_FROM_WELLS = lazy_re(r"\b(?:from|out\s+of|of)\s+(?:the\s+|each\s+|all\s+|every\s+)?"
                         r"(?:[\w-]+\s+){0,2}?(?:wells?|columns?|rows?|plates?|[A-P]\d{1,2})\b",
                         re.I)
_DISPENSE_VERBS = frozenset({"add", "dispense", "pipette", "pipet", "deliver", "load",
                             "transfer", "distribute", "expel", "put"})


def is_pickup_before_dispense(clause: str, clauses: list[str]) -> bool:
    """True when ``clause`` (a remove verb with a volume) only loads the pipette for the
    dispense clause that follows it in the same sentence."""
    if not find_volumes(clause) or _FROM_WELLS.search(clause):
        return False
    try:
        index = clauses.index(clause)
    except ValueError:
        return False
    if index + 1 >= len(clauses):
        return False
    following = clauses[index + 1]
    hit = clause_verb(following)
    return hit is not None and hit.lemma in _DISPENSE_VERBS and not find_volumes(following)


_FILLED = lazy_re(
    r"\b(?:fill|load|charge)\w*\s+(?:the\s+|a\s+)?(?:[\w-]+\s+){0,2}?(?:reservoir|trough|basin|"
    r"boat)\s+with\s+(?:the\s+)?(?P<a>[^,;.]+?)\s*(?:[,;.]|$)|"
    r"\b(?:pour|put|place|transfer|decant|load)\w*\s+(?:the\s+)?(?P<b>[^,;.]+?)\s+(?:in|into|to)\s+"
    r"(?:the\s+|a\s+)?(?:[\w-]+\s+){0,2}?(?:reservoir|trough|basin|boat)\b", re.I)


def reservoir_liquid(before: str) -> str:
    """The liquid the sentence put in a reservoir before the pipette took it up: "Fill the
    trough with conjugate, ..." -> "conjugate"; "" when it names none."""
    matches = list(_FILLED.finditer(before))
    if not matches:
        return ""
    return (matches[-1].group("a") or matches[-1].group("b") or "").strip()
