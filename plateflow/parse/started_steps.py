"""A step said as its start: "shake 5 s, then the script starts the kinetic read: 460 nm".

"Start" is no verb of a step, so the clause splitter did not cut before "then the script
starts the kinetic read" (nor before "then start the read"), and the read was lost inside the
shake's clause.  :func:`starts_a_step` says whether a piece opens with a starting verb - its
subject (a script, the reader) or none before it - and a step's noun after it; the words are
in ``lexicon/started_steps.yaml``.  Read alone, such a clause is the step it starts.

An instruction that starts a read with no wavelength of its own ("Start the read within 2 min
of adding the substrate", "Begin reading no more than 1 min after adding X") was no step at
all, or its lead time became a wait before nothing: :func:`started_read` says it as the read
("Read within 2 min of adding the substrate"), whose lead time is a limit on the read.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import ReadStep
from plateflow.parse.alternation import trie_alternation
from plateflow.parse.context import Draft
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


@cache
def _started() -> re.Pattern[str]:
    data = lexicon("started_steps.yaml")
    verbs = trie_alternation(data["start_verbs"], gap=r"\s+")
    nouns = trie_alternation(data["step_nouns"], gap=r"\s+")
    return re.compile(rf"^\s*(?:then\s*,?\s+)?(?:{verbs})\s+(?:(?:the|a|an)\s+)?"
                      rf"(?P<kind>(?:[\w-]+\s+){{0,2}})(?:{nouns})\b\s*", re.I)


def started_read(clause: str, last: Draft | None = None) -> str | None:
    """The instruction ``clause`` that starts a read ("Start the read within 2 min of adding
    X", "Begin the kinetic measurement ...") said as that read ("Read within 2 min of adding
    X", "Read kinetic ..."), or None when it starts none.  Every noun of the table's
    ``step_nouns`` names a read.  Right after a read (``last``, the draft before) it is a
    note that limits that read ("Read ... every 2 min. Start the first read within 60 s of
    X", :mod:`plateflow.parse.time_limit`): None."""
    if not clause[:12].lstrip().lower().startswith(("start", "begin", "launch", "initiat",
                                                    "trigger", "kick", "fire", "then")):
        return None  # (most clauses: one string test, no pattern)
    if last is not None and isinstance(last.step, ReadStep):
        return None
    found = _started().match(clause)
    if found is None:
        return None
    return f"Read {found.group('kind')}{clause[found.end():]}".rstrip()
