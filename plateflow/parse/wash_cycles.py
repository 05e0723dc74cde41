"""A wash done by hand as an addition and a removal: "add 100 µL medium (this is the wash) ...
invert the plate, pull off the remaining wash solution".

The text gives the two halves as separate steps and calls them a wash only in passing (the
removal takes "the wash solution", or the addition says "for this wash").  Read as written,
the plate would get a dispense of the liquid that stays; :func:`fold_named_washes` makes
such an addition and the removals right after it one wash with the added liquid and volume.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep, RemoveStep, WashStep
from plateflow.parse.context import Draft
from plateflow.parse.lazy import lazy_re

_WASH_WORD = lazy_re(r"\bwash(?:es|ing)?\b(?!\s+(?:the\s+)?(?:flask|tube|cells\s+in))", re.I)


def fold_named_washes(drafts: list[Draft]) -> list[Draft]:
    """An addition followed by removals, one of them (or the addition) naming a wash: a wash."""
    out: list[Draft] = []
    index = 0
    while index < len(drafts):
        draft = drafts[index]
        step = draft.step
        end = index + 1
        while end < len(drafts) and isinstance(drafts[end].step, RemoveStep):
            end += 1
        removals = drafts[index + 1:end]
        # a liquid named as a wash ("Add 300 µL wash buffer. Dump it. Repeat 3 times.") is
        # the repeat pass's work; this one is for a liquid the text calls a wash in passing
        if isinstance(step, DispenseStep) and not step.from_layout and removals and not \
                _WASH_WORD.search(step.reagent) and any(
                _WASH_WORD.search(d.clause) for d in [draft, *removals]):
            wash = WashStep(repeats=1, volume_ul=step.volume_ul, reagent=step.reagent,
                            target=step.target, span=step.span, warnings=list(step.warnings))
            out.append(Draft(step=wash, span=draft.span, clause=draft.clause, plate_cue=True,
                             block=draft.block))
            index = end
            continue
        out.append(draft)
        index += 1
    return out
