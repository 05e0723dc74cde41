""""Medium removed from all wells", "Wells rinsed once with 150 µL PBS", "Plate shaken 10 min":
a checklist's or a run log's report of a step drops the passive's auxiliary.  The readers of
methods prose know the passive with it ("the medium was removed"), so a clause that starts
with a short subject and the participle of an emptying, washing or shaking verb
(``verbs.ACTIONS``) is read with "was" or "were" put in.

The subject is one to four words with no verb and no function word ("Treatment medium",
"NR medium", "Wells"); a clause that starts with a number ("100 µL X added per well"), a
verb or a preposition, and a participle of bench work ("Samples diluted 1:10", whose words
the manual step keeps), are left as written.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.verbs import ACTIONS, IRREGULAR_PARTICIPLES, clause_verb, lemma

_REDUCED = lazy_re(
    rf"(?:^|(?<=; ))(?P<subject>(?:[A-Za-z][\w/+-]*\s+){{1,4}}?)"
    rf"(?P<verb>[a-z]+ed|{IRREGULAR_PARTICIPLES})\b(?!\s+(?:by|as)\b)(?P<rest>[^;]*)")
_OPS = frozenset({"remove", "wash", "shake"})
"""The steps whose reduced passive the readers missed ("Medium removed", "Wells rinsed once",
"Plate shaken 10 min"); "X added per well", "Incubated 3 h" and "Plate read at 450 nm" are
read as written, and "gain fixed", "strips put back", "reagent kept dark" are no such step."""
_FINITE = lazy_re(r"\b(?:is|are|was|were)\b")
"""A finite verb later in the clause: "the reagent kept in the dark is taken out" is a
reduced relative clause, not a report."""
_FUNCTION_WORDS = frozenset({
    "then", "and", "or", "but", "is", "are", "was", "were", "be", "been", "being", "not", "to",
    "will", "shall", "has", "have", "had", "after", "before", "when", "once", "if", "until",
    "while", "with", "of", "by", "for", "in", "on", "at", "from", "as", "into", "onto", "it",
    "they", "this", "that", "these", "those", "which", "who", "we", "i", "you", "he", "she",
    "there", "here", "also", "no"})
"""Words no subject of a reduced passive holds: the clause is something else."""
_DETERMINERS = frozenset({"the", "a", "an", "all", "each", "every", "any", "its", "their"})
"""A subject ends with its noun: "the washed plate" is no report."""
_PASSIVE_AUX = lazy_re(r"\b(?:is|are|was|were|be|been|being|get|gets|got)\s*$", re.I)


def _with_auxiliary(match: re.Match[str]) -> str:
    subject, verb = match.group("subject"), match.group("verb")
    words = subject.split()
    if any(w.lower() in _FUNCTION_WORDS for w in words) or _PASSIVE_AUX.search(subject) or \
            words[-1].lower() in _DETERMINERS or \
            clause_verb(subject.strip()) is not None or \
            ACTIONS.get(lemma(verb) or "") not in _OPS or _FINITE.search(match.group("rest")):
        return match.group(0)
    last = words[-1].lower()
    aux = "were" if last.endswith("s") and not last.endswith("ss") else "was"
    return f"{subject}{aux} {verb}{match.group('rest')}"


_IRREGULAR = lazy_re(IRREGULAR_PARTICIPLES)
"""An irregular participle anywhere (compiled once: the test runs on every sentence)."""


def reduced_passive_with_auxiliary(text: str) -> str:
    """``text`` with "was"/"were" before the participle of each reduced passive of a step
    verb at a clause's start ("Medium removed" -> "Medium was removed"); other text unchanged."""
    if "ed" not in text and not _IRREGULAR.search(text):
        return text
    return _REDUCED.sub(_with_auxiliary, text)
