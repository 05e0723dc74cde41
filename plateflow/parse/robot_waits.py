"""A wait said with a robot script's word after another clause: "NO, plate stays on slot 1 -
just delay 15 min at room temperature", "Plate stays on the deck, delay 10 min at RT".

"delay" is no verb of the readers (a read's "delay 50 µs" is a setting), so the clause
splitter did not cut before it and the wait was lost in the clause about where the plate
stays.  :func:`opens_timed_wait` says whether a piece opens with such a word and a time in
minutes or hours; the words are in ``lexicon/robot_waits.yaml``.  Read alone, the piece is
the incubation it says.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon


@cache
def _pattern() -> re.Pattern[str]:
    data = lexicon("robot_waits.yaml")
    words = trie_alternation(data["words"], gap=r"\s+")
    openers = trie_alternation(data["openers"], gap=r"\s+")
    return re_compile(
        rf"\s*(?:(?:{openers})\s+)?(?:{words})\s+(?:for\s+)?\d+(?:[.,]\d+)?\s*"
        r"(?:min(?:utes?|s)?|h(?:ours?|rs?)?)\b", re.I)


def opens_timed_wait(rest: str) -> bool:
    """``rest`` (what follows a clause's joint) opens with a script's wait word and a time in
    minutes or hours ("just delay 15 min", "wait for 2 h"): a wait of its own."""
    return _pattern().match(rest[:60]) is not None
