""""Transfection mix is made in tubes ... and I added 10 µL of that per well": a preparation
said in the passive names the liquid that a later "it" / "that" / "this" adds, as an
imperative "Prepare the transfection mix" does (``read_notes._manual_clause``).

Such a clause is bench work as its imperative is: "DTNB was dissolved in buffer A", "the
standards were prepared in diluent", "the enzyme is kept on ice" are listed as MANUAL work
(:func:`passive_bench_verb`), never dropped for having no plate verb."""

from __future__ import annotations

import re

from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.reagents import clean_phrase, is_generic, is_reagent_phrase
from plateflow.parse.verbs import IRREGULAR_PARTICIPLES, MANUAL_VERBS, lemma

_PREPARED = lazy_re(
    r"^\s*(?:the\s+)?(?P<liquid>[A-Za-z][\w +/-]{2,50}?)\s+(?:is|are|was|were)\s+"
    r"(?:(?:freshly|then|first|always|usually)\s+)?(?P<verb>made|[a-z]+ed)\b", re.I)

_PREPARING = frozenset({"make", "prepare", "dilute", "mix", "combine", "reconstitute",
                        "dissolve"})
"""Verbs whose passive subject is a liquid made for the plate steps."""
_NO_LIQUID = frozenset({"everything", "all", "it", "this", "that", "they", "these", "those",
                        "each", "both", "nothing", "something"})
"""Subjects that name no liquid ("Everything is made up ...")."""


_BENCH_PASSIVE = lazy_re(
    r"\b(?:is|are|was|were|(?:should|must|can|will)\s+be)\s+(?:(?:freshly|then|first|always|"
    r"usually|also|immediately|separately|briefly|gently|carefully|subsequently|finally)\s+)*"
    rf"(?P<verb>[a-z]+(?:ed|en)|{IRREGULAR_PARTICIPLES}|made|frozen)\b", re.I)


_NOT_BENCH = frozenset({"follow", "see", "refer", "design", "save", "view", "visit", "note",
                        "remember", "consult", "contact", "plan"})
"""Manual verbs whose passive is no bench work: "the colour was followed at 412 nm" is a read,
"as is seen in Fig. 2", "the kit is designed for 96 wells", "it is saved as the last layout"
describe."""


def passive_bench_verb(clause: str) -> str | None:
    """The bench verb of a passive clause ("DTNB was dissolved in buffer A" -> "dissolve",
    "ATCI was freshly made in water" -> "make"), or None when its passive verb is no bench
    verb (plate verbs are read as steps before this is asked)."""
    if " " not in clause:
        return None
    for match in _BENCH_PASSIVE.finditer(clause):
        verb = lemma(match.group("verb"))
        if verb is not None and verb in MANUAL_VERBS and verb not in _NOT_BENCH:
            return verb
    return None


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
