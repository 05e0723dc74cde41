"""Weekday labels that open a line ("Mon: I seeded ...", "Wed morning (you): aspirate ...",
``lexicon/weekdays.yaml``): when a step was done, never a part of the step.

:func:`blank_weekday_labels` blanks each such label (same length: the offsets of the text
stay valid), as :mod:`.time_stamps` blanks a clock that opens a line.  A label needs its
separator (":" or a dash) so that a sentence that starts with a weekday's word ("Sat on
the bench for 10 min") stays as it is.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon


@cache
def _label() -> re.Pattern[str]:
    data = lexicon("weekdays.yaml")
    days = trie_alternation(data["days"], gap=r"\s+")
    parts = trie_alternation(data["parts_of_day"], gap=r"\s+")
    return re_compile(
        rf"(?m)^(?P<lead>[ \t]*(?:[-*•][ \t]+)?)(?P<label>(?:{days})\b\.?"
        rf"(?:[ \t]+(?:{parts})\b)?(?:[ \t]*\([^()\n]{{0,30}}\))?[ \t]*(?::|[-–—](?=[ \t])))",
        re.I)


def blank_weekday_labels(text: str) -> str:
    """``text`` with each line-opening weekday label ("Mon:", "Wed afternoon:", "Tuesday -")
    blanked to spaces."""
    low = text.lower()
    if not any(day in low for day in ("mon", "tue", "wed", "thu", "fri", "sat", "sun")):
        return text  # (most texts)
    return _label().sub(lambda m: m.group("lead") + " " * len(m.group("label")), text)
