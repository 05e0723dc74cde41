"""A short timed shake before a wait or before the read is a mix, not an incubation.

``build_shake`` reads a shake of five minutes or more as an incubation with shaking ("shake
the plate 30 min at 500 rpm" is the wait itself).  When the text's next step is a wait of
its own ("shaker 5' @ 500 rpm" / "inc RT 60', no shaking"; "mix on a plate shaker 5 min,
then incubate 1 h"), the shake was the mixing before it: a ``shake`` step, as a shorter
one is.  The same holds for the shake right before the read ("100 µL DMSO per well; shaker
10 min, 300 rpm; read A570"): it dissolves or evens out what the read measures.  A shake with
a temperature, or one the text calls an incubation, stays a wait.
"""

from __future__ import annotations

from plateflow.model.protocol import IncubateStep, ReadStep, ShakeStep
from plateflow.model.quantities import resolve
from plateflow.parse.context import Draft
from plateflow.parse.lazy import lazy_re

MIX_LIMIT_S = 600.0
"""The longest shake read as a mix before a wait (ten minutes)."""
_SHAKE_WORDS = lazy_re(r"\b(?:shak\w*|mix\w*|agitat\w*)")
"""Words of a shake in the lower-cased clause."""
_WAIT_WORDS = lazy_re(r"(?i:\b(?:incubat\w*|inc|wait\w*|leave|left|stand\w*|rest)\b)|\bRT\b|°")
"""Words of a wait: a clause with one is an incubation that shakes."""


def mixing_shakes(drafts: list[Draft]) -> list[Draft]:
    """``drafts`` with each short shaken wait that comes just before another wait or the read
    read as a shake (in place)."""
    for index, draft in enumerate(drafts[:-1]):
        step = draft.step
        if type(step) is not IncubateStep or (step.shake_rpm is None and not (
                step.duration_s is not None and _SHAKE_WORDS.search(draft.clause.lower()))):
            continue  # (most steps: one test; "on an orbital shaker for 10 min": no speed said)
        if step.temperature_c is not None or not isinstance(drafts[index + 1].step,
                                                               (IncubateStep, ReadStep)):
            continue
        seconds = resolve(step.duration_s)
        if not isinstance(seconds, int | float) or seconds > MIX_LIMIT_S:
            continue
        clause = draft.clause.lower()
        if not _SHAKE_WORDS.search(clause) or _WAIT_WORDS.search(draft.clause):
            continue
        draft.step = ShakeStep(duration_s=step.duration_s, speed_rpm=step.shake_rpm,
                               warnings=step.warnings)
    return drafts
