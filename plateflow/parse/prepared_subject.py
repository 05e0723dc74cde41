""""Transfection mix is made in tubes ... and I added 10 µL of that per well": a preparation
said in the passive names the liquid that a later "it" / "that" / "this" adds, as an
imperative "Prepare the transfection mix" does (``read_notes._manual_clause``)."""

from __future__ import annotations

import re

from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.reagents import clean_phrase, is_generic, is_reagent_phrase
from plateflow.parse.verbs import lemma

_PREPARED = lazy_re(
    r"^\s*(?:the\s+)?(?P<liquid>[A-Za-z][\w +/-]{2,50}?)\s+(?:is|are|was|were)\s+"
    r"(?:(?:freshly|then|first|always|usually)\s+)?(?P<verb>made|[a-z]+ed)\b", re.I)

_PREPARING = frozenset({"make", "prepare", "dilute", "mix", "combine", "reconstitute",
                        "dissolve"})
"""Verbs whose passive subject is a liquid made for the plate steps."""
_NO_LIQUID = frozenset({"everything", "all", "it", "this", "that", "they", "these", "those",
                        "each", "both", "nothing", "something"})
"""Subjects that name no liquid ("Everything is made up ...")."""


def note_prepared_subject(ctx: ParseContext, clause: str) -> None:
    """Set ``ctx.subject`` to the liquid a passive preparation clause names ("Transfection
    mix is made in tubes" -> "Transfection mix"); other clauses leave it as it is."""
    match = _PREPARED.match(clause)
    if match is None or lemma(match.group("verb")) not in _PREPARING:
        return
    phrase = clean_phrase(match.group("liquid"))
    if phrase and phrase.lower() not in _NO_LIQUID and is_reagent_phrase(phrase) and \
            not is_generic(phrase):
        ctx.subject = phrase
