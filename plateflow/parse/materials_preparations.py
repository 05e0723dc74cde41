"""A line of a materials or reagents list that says how the user makes a liquid.

"Reagents" and "Materials" sections list what the run needs, and their lines are no steps.
A line there that says how a liquid is made ("Working reagent (WR): 50 parts A + 1 part B,
made fresh", "BSA standards 0-2000 ug/mL made in lysis buffer") is still work for the person
before the run: it was dropped without a line, so a MANUAL item lists it.  The words are in
``lexicon/materials_preparations.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lexicons import lexicon


@cache
def _patterns() -> tuple[re.Pattern[str], re.Pattern[str]]:
    data = lexicon("materials_preparations.yaml")
    participles = trie_alternation(map(str, data["participles"]), gap=r"\s+")
    imperatives = trie_alternation(map(str, data["imperatives"]), gap=r"\s+")
    return (re.compile(rf"\b(?:{participles})\b", re.I),
            re.compile(rf"^\W*(?:{imperatives})\b", re.I))


def states_a_preparation(heading: str, line: str) -> bool:
    """Whether ``line`` under a materials ``heading`` says how a liquid is made."""
    from plateflow.parse.sections import _SECTION_MATERIALS

    if not _SECTION_MATERIALS.search(heading or ""):
        return False
    participle, imperative = _patterns()
    return bool(participle.search(line) or imperative.match(line))
