"""A fronted phrase before a clause's step: "After blocking, wash ...", "With fresh tips
for each column, the P300 dispenses ...", "After mixing column 10 throw away ...".

The phrase says when or how; the step is the clause after it.  :func:`split_fronted` cuts
the phrase off (the sentence reader keeps it as the step's prefix: a "when" it may need).
"""

from __future__ import annotations

import itertools

from plateflow.parse.clauses import is_base_verb_start
from plateflow.parse.lazy import lazy_re
from plateflow.parse.methods_prose import passive_main, when_prefix
from plateflow.parse.read_patterns import _LEADING_SUB, _LEADING_SUB_BARE
from plateflow.parse.verbs import clause_verb

_WORD_START = lazy_re(r"(?<!\S)\S+")


def _object_then_verb(clause: str, at: int) -> int | None:
    """Where the step's verb starts after a fronted gerund's object of up to three words
    ("After mixing [column 10] throw away ..."), or None."""
    for word in itertools.islice(_WORD_START.finditer(clause, at), 1, 4):
        if is_base_verb_start(clause[word.start():]):
            return word.start()
    return None


def split_fronted(clause: str) -> tuple[str, str]:
    """(the fronted phrase, the clause of the step), or ("", ``clause``) when none fronts it."""
    # (a fronted phrase with its comma: the comma test first, the pattern needs one)
    sub = (_LEADING_SUB.match(clause) if "," in clause else None) or \
        _LEADING_SUB_BARE.match(clause)
    if sub is None:
        return "", clause
    rest = clause[sub.end():]
    if is_base_verb_start(rest):
        return sub.group("prefix"), rest
    if passive_main(sub.group("prefix"), rest):
        # "After blocking, plates were washed": the step is the passive main clause
        return when_prefix(sub.group("prefix")), rest
    said = clause_verb(rest)
    if said is not None and said.form == "subject":
        # "With fresh tips for each column, the P300 multi-channel dispenses ...": the robot
        # (or "you") says the step after the fronted phrase
        return sub.group("prefix"), rest
    if "," not in sub.group(0) and (verb_at := _object_then_verb(clause, sub.end())) is not None:
        # "After mixing column 10 throw away ...": the gerund's object, then the step
        return clause[:verb_at].strip(), clause[verb_at:]
    return "", clause


__all__ = ["split_fronted"]
