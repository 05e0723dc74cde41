"""A liquid replaced in one clause is two steps: the old liquid out, the new one in.

"Replace the medium with 100 µL of fresh medium containing the drug", "The culture medium was
aspirated and replaced with 100 µL of treatment medium", "exchange the supernatant for 50 µL
PBS": one verb says both moves.  Read as one dispense, the old liquid stays in the wells
(and the well overflows, or the drug is diluted 1:2); read as one removal, the new liquid
never arrives; so too "change the medium, adding 100 µL fresh medium".
:func:`medium_change_as_steps` writes the clause as "Remove the medium, then add ...", which
the reader knows.  The words are in ``lexicon/medium_changes.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon


@cache
def _patterns() -> tuple[re.Pattern[str], re.Pattern[str]]:
    table = lexicon("medium_changes.yaml")

    def words(key: str) -> str:
        return phrase_alternation(str(w).lower() for w in table[key])

    old = rf"(?P<old>(?:the\s+)?(?:[\w-]+\s+){{0,2}}?(?:{words('old')}))"
    new = rf"\s+(?:{words('with')})\s+(?P<new>(?:about\s+|~\s*)?\d.*)$"
    imperative = re.compile(rf"^\s*(?:{words('replace')})\s+{old}{new}", re.I)
    passive = re.compile(
        rf"^\s*{old}\s+(?:was|were|is|are)\s+(?:then\s+|next\s+|carefully\s+|gently\s+)?"
        rf"(?:(?:{words('emptied')})\s+(?:\w+\s+){{0,3}}?and\s+)?(?:{words('replaced')}){new}",
        re.I)
    return imperative, passive


_ADDING = lazy_re(
    r"^\s*(?:change|replace|refresh|exchange)\s+(?:the\s+)?(?P<m>(?:culture\s+)?medi(?:a|um))"
    r"(?P<where>\s+(?:in|of|from|on)\s+(?:the\s+)?[^,;]{0,30}?\bcells)?\s*,?\s*"
    r"(?:by\s+)?adding\s+", re.I)
"""A medium change written as one verb: the old medium goes out, the stated volume goes in."""


def medium_change_as_steps(text: str) -> str:
    """``text`` as "Remove the <old>, then add <new>" when it replaces a liquid in the
    wells with a stated volume of another (module doc), else ``text`` unchanged."""
    changed = _ADDING.match(text)
    if changed:
        # "Change media in the plated cells, adding 100 µL media": empty, then refill
        where = re.sub(r"^\s*\w+", " from", changed.group("where") or "")
        return f"Remove the {changed.group('m')}{where}, then add {text[changed.end():]}"
    if "replac" not in text.lower() and not re.search(r"exchang|substitut|swap", text, re.I):
        return text  # most clauses: one cheap test
    for pattern in _patterns():
        found = pattern.match(text)
        if found:
            old = re.sub(r"^the\s+", "", found.group("old").strip(), flags=re.I)
            return f"Remove the {old}, then add {found.group('new').strip()}"
    return text
