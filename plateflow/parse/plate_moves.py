"""A plate-to-plate move in one sentence ("transfer 50 µL of each dilution from the dilution
plate into the coated plate"): which plate the liquid leaves and which it enters, for
:func:`plateflow.parse.plates.plate_plan`."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING

from plateflow.parse.lazy import lazy_re

if TYPE_CHECKING:
    from plateflow.parse.plates import Mention

TO_WORDS = lazy_re(r"\b(?:to|into|onto)\b", re.I)
FROM_WORDS = lazy_re(r"\b(?:from|out\s+of)\b", re.I)
_MOVE_VERB = lazy_re(
    r"\b(?:transfer\w*|pipett?e?\w*|aspirat\w*|dispens\w*|add\w*|mov(?:e|ed|es|ing)\s+(?=\d)|"
    r"load\w*|distribut\w*|plat(?:e|ed|ing)\s+(?=\d)|replica|stamp\w*|tak(?:e|es|ing)\s+(?=\d))\b",
    re.I)


@dataclass(frozen=True)
class Move:
    """Liquid moved from one plate into another in one sentence."""

    source: str
    target: str


def plate_move(text: str, found: list[Mention], current: str) -> Move | None:
    """The plate-to-plate move a sentence states, if any."""
    if not _MOVE_VERB.search(text):
        return None
    keyed = [m for m in found if m.key not in ("", "same")]
    if len(keyed) >= 2:
        first, last = keyed[0], keyed[-1]
        if first.key != last.key and TO_WORDS.search(text, first.end, last.start):
            if FROM_WORDS.search(text, first.end, last.start) and not FROM_WORDS.search(
                    text, 0, first.start):
                return Move(last.key, first.key)  # "to the assay plate ... from the dilution"
            return Move(first.key, last.key)
        return None
    if len(keyed) == 1:
        only = keyed[0]
        window = " ".join(text[max(0, only.start - 90):only.start].split())[-60:]  # (a wrap)
        froms, tos = list(FROM_WORDS.finditer(window)), list(TO_WORDS.finditer(window))
        last_from = froms[-1].start() if froms else -1
        last_to = tos[-1].start() if tos else -1
        if last_from > last_to and only.key != current:
            return Move(only.key, current or "")  # "from the dilution plate into the wells"
        if last_to > last_from and only.key != current and current:
            return Move(current, only.key)  # "transfer 100 µL into the Costar plate"
    return None
