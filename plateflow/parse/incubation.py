"""Incubation details stated anywhere in a sentence, not only in the incubation's clause.

"On an orbital shaker (450 rpm), incubate for 2 h", "Incubate 1 h at 37 °C and shake at
700 rpm", "place it on a shaker set to 600 rpm and incubate 45 min": the shaking belongs
to the incubation of the same sentence.  A shake with no time of its own beside an
incubation is that incubation's shaking, not a step of its own.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import IncubateStep, ShakeStep
from plateflow.parse.context import ParseContext
from plateflow.parse.quantities import find_speeds
from plateflow.parse.steps import SHAKING

_NO_SHAKING = re.compile(r"\b(?:no|without|not)\s+(?:\w+\s+)?(?:shak|agitat|mixing)", re.I)


def shaking_of_the_sentence(ctx: ParseContext, text: str, start: int) -> None:
    """Give the incubation read from the sentence at ``start`` the shaking the sentence states."""
    drafts = ctx.drafts_at(start)
    incubations = [d for d in drafts if isinstance(d.step, IncubateStep)]
    if len(incubations) != 1 or not SHAKING.search(text) or _NO_SHAKING.search(text):
        return
    step = incubations[0].step
    speeds = find_speeds(text)
    loose = [d for d in drafts if isinstance(d.step, ShakeStep) and d.step.duration_s is None]
    if step.shake_rpm is None:
        speed = speeds[0].value if speeds else next(
            (d.step.speed_rpm for d in loose if d.step.speed_rpm is not None), None)
        step.shake_rpm = speed
        if speed is None and not any(w.startswith("shaking speed") for w in step.warnings):
            step.warnings.append("shaking speed not stated; the robot will need one (rpm)")
        elif speed is not None:
            step.warnings = [w for w in step.warnings if not w.startswith("shaking speed")]
    for draft in loose:
        ctx.remove_draft(draft)
