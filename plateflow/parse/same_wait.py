"""A wait said again by its duration with "the" ("Leave the lid on for the 30 min", "Keep the
plate closed during the 30 min of the incubation"): the incubation the step before is, not a
second one after it.

The definite article names a time the text gave already; when the step just read is an
incubation of that duration, the clause adds nothing to the plan (the plate waits once).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import IncubateStep
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_durations

_THE_TIME = lazy_re(r"\b(?:during|for|through(?:out)?|over|of|within)\s+the\s*$", re.I)


def is_the_same_wait(drafts: list, step: IncubateStep, clause: str) -> bool:
    """``step`` (built from ``clause``) is the last draft's incubation said again."""
    if not drafts or not isinstance(drafts[-1].step, IncubateStep):
        return False
    before = drafts[-1].step
    if step.duration_s is None or before.duration_s != step.duration_s:
        return False
    return any(_THE_TIME.search(clause[:d.start]) for d in find_durations(clause))
