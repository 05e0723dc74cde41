"""Words that open a subordinate clause, whose passive is no step of its own.

"... when the detection antibody is added" is a condition; "..., in the same order as the
substrate was added" names the order of an earlier addition (read as a step, it was a second
addition of an unnamed liquid, which the run filled with the samples, after the stop).  The
order phrases' words are in ``lexicon/order_phrases.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lexicons import lexicon

_CONDITION = (
    r"when|whenever|if|once|while|because|since|until|whereas|although|though|"
    r"(?:after|before)(?!\s+(?:a\s+|an\s+)?(?:further\s+|another\s+)?\d[\d.,]*\s*"
    r"(?:s|secs?|seconds?|min|mins|minutes?|h|hrs?|hours?)\b(?:\s+(?:delay|wait|pause|lag|"
    r"interval|incubation))?\s*,?\s+(?:the|a|an)\b)|as\s+soon\s+as|unless")
"""A subordinating word opens a condition ("when the antibody is added"); "after a 2 s delay
the signal is integrated", "after 5 min the plate is read" open with a time phrase, no
clause."""


@cache
def _subordinate() -> re.Pattern[str]:
    data = lexicon("order_phrases.yaml")
    openers = trie_alternation(data["openers"])
    nouns = trie_alternation(data["nouns"])
    return re.compile(rf"\b(?:{_CONDITION}|(?:{openers})\s+the\s+(?:same\s+)?(?:{nouns}))\b",
                      re.I)


def subordinate_opener(clause: str) -> re.Match[str] | None:
    """The first word or phrase of ``clause`` that opens a subordinate clause (a condition,
    or an order phrase such as "in the same order as"), or None."""
    return _subordinate().search(clause)
