"""A step said as its start: "shake 5 s, then the script starts the kinetic read: 460 nm".

"Start" is no verb of a step, so the clause splitter did not cut before "then the script
starts the kinetic read" (nor before "then start the read"), and the read was lost inside the
shake's clause.  :func:`starts_a_step` says whether a piece opens with a starting verb - its
subject (a script, the reader) or none before it - and a step's noun after it; the words are
in ``lexicon/started_steps.yaml``.  Read alone, such a clause is the step it starts.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon


@cache
def _pattern() -> re.Pattern[str]:
    data = lexicon("started_steps.yaml")
    verbs = trie_alternation(data["start_verbs"], gap=r"\s+")
    nouns = trie_alternation(data["step_nouns"], gap=r"\s+")
    return re_compile(
        rf"\s*(?:then\s+)?(?:(?:the|a|an|our|your|my)\s+)?(?:[\w-]+\s+){{0,2}}?(?:{verbs})\s+"
        rf"(?:(?:the|a|an)\s+)?(?:[\w-]+\s+){{0,2}}?(?:{nouns})\b", re.I)


def starts_a_step(rest: str) -> bool:
    """``rest`` (what follows a clause's joint) opens with the start of a step ("then the
    script starts the kinetic read", "start the measurement")."""
    return _pattern().match(rest[:120]) is not None
