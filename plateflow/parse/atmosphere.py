"""Cell-culture incubations: "37 °C, 5% CO2, 24 h", "in a humidified incubator overnight".

An incubation whose sentence names a CO2 atmosphere or a cell-culture incubator
(``lexicon/incubators.yaml``) cannot run on the deck: :func:`atmosphere_of_the_sentence`
records what the text says in ``IncubateStep.atmosphere``, and the compiler sends the
plate to the incubator at a pause (``compile/environment.py``).
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import IncubateStep
from plateflow.parse.context import ParseContext
from plateflow.parse.gate import Gated, gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_PERCENT = r"(?:\d+(?:[.,]\d+)?\s*%\s*(?:\(v/v\)\s*)?)?"
_LEFT_FROM = lazy_re(r"\b(?:from|out\s+of|off)\s+(?:the\s+|a\s+|an\s+)?(?:\w+\s+)?$", re.I)
"""The plate leaves the incubator ("taken out of the humidified incubator"): no incubation there."""


@cache
def _pattern() -> Gated:
    data = lexicon("incubators.yaml")
    phrases = sorted(data["incubator"] + data["atmosphere"] + data.get("bare", []), key=len,
                     reverse=True)
    words = "|".join(r"[\s-]*".join(re.escape(w) for w in re.split(r"[\s-]+", p))
                     for p in phrases)
    # every match holds the first word of one phrase (the words may be joined by nothing)
    firsts = tuple(sorted({re.split(r"[\s-]+", p.strip(" \t-"))[0].lower()
                           for p in phrases} - {""}))
    return gated(rf"(?<![a-z0-9]){_PERCENT}(?:{words})(?![a-z0-9])"
                 r"(?!\s*-?\s*(?:free|independent|less)\b)", firsts, re.I)  # CO2-free media


def incubator_named(text: str) -> str | None:
    """The cell-culture incubator or atmosphere ``text`` names, as written, or None."""
    found: list[str] = []
    for match in _pattern().finditer(text):  # "a humidified incubator with 5% CO2": both
        if _LEFT_FROM.search(text, max(0, match.start() - 24), match.start()):
            continue  # "removed from the incubator and left at RT": where the plate was
        said = " ".join(match.group(0).split())
        if said.lower() not in (f.lower() for f in found):
            found.append(said)
    return ", ".join(found) or None


def atmosphere_of_the_sentence(ctx: ParseContext, text: str, start: int) -> None:
    """Give the incubation read from the sentence at ``start`` the incubator it names."""
    named = incubator_named(text)
    if named is None:
        return
    for draft in ctx.drafts_at(start):
        if isinstance(draft.step, IncubateStep) and draft.step.atmosphere is None:
            draft.step.atmosphere = named
