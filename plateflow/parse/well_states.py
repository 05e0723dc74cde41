"""Sentences that say what some wells hold, with no volume: "Perimeter wells contain water
only", "Edge wells: PBS only (no cells)", "Column 12 holds medium alone".

Such a sentence describes the plate for the person who sets it up.  It is no robot step
(there is no volume to dispense), but it must not vanish: the reader lists it as plate
setup and warns, saying how to make it a step.  The verbs and words of a stated content
are ``content_states`` in ``lexicon/wells.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes

_SUBJECT = lazy_re(
    r"^\s*(?:the\s+|all\s+)?(?:(?:[\w-]+\s+){0,2}?wells?\b|rows?\s+[A-P]\b|columns?\s+\d{1,2}\b|"
    r"[A-P]\d{1,2}\s*(?:-|–|to)\s*[A-P]\d{1,2}\b)", re.I)
"""A sentence that starts with wells: "Perimeter wells", "Row H", "Column 12", "A1-A12"."""


@cache
def _state() -> re.Pattern[str]:
    table = lexicon("wells.yaml")
    return re.compile(rf"\b(?:{trie_alternation(map(str, table['content_states']))})\b", re.I)


def states_well_contents(text: str) -> bool:
    """True for a sentence whose subject is wells and that states what they hold (a content
    verb, "only", or a label's colon) without a volume."""
    subject = _SUBJECT.match(text)
    if subject is None or find_volumes(text):
        return False
    rest = text[subject.end():]
    return rest.lstrip().startswith(":") or bool(_state().search(rest))


_NOTHING = lazy_re(r"\b(?:no|not|nothing|none|empty|without|unused)\b", re.I)
""""Row H receives no standard", "columns 9-12 stay empty": nothing to dispense, no warning."""


def contents_warning(line: int, text: str, short: str) -> str | None:
    """The warning for such a sentence, naming its line and the fix; None when it says that
    the wells get nothing (there is no step to write)."""
    if _NOTHING.search(re.sub(r"\([^()]*\)", " ", text)):  # "PBS only (no cells)" gets PBS
        return None
    return (f"line {line}: '{short}' says what wells hold but gives no volume: listed as plate "
            "setup for the person; for the robot to fill them, write the step with its volume "
            "(e.g. 'Add 200 µL of water to the perimeter wells')")


@cache
def _placed() -> re.Pattern[str]:
    verbs = trie_alternation(map(str, lexicon("wells.yaml")["placing_verbs"]), gap=r"\s+")
    return re.compile(
        rf"\b(?:{verbs})\s+(?:in|into|to)\s+(?:the\s+)?(?:wells?\s+|rows?\s+|columns?\s+|"
        r"cols?\.?\s+)?(?:[A-P]\d{1,2}\b|[A-P]\b|\d{1,2}\b)", re.I)


def places_a_liquid(text: str) -> bool:
    """True for a sentence that says where a liquid sits on the plate, naming the wells, with
    no volume ("Purified His-GFP (0-500 ng/ml) goes in column 1 as the standard"): a
    statement of the layout for the person, not a step."""
    return not find_volumes(text) and _placed().search(text) is not None
