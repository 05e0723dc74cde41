"""Time limits between steps: "read within 10 minutes of adding the stop solution".

A stopped colour fades and a kinetic signal drifts, so a kit's time limit for the read
is part of the assay.  :func:`time_limit_of_the_sentence` keeps it on the read of the
sentence (``ReadStep.within_s`` and ``within_of``); the validator checks the plan's time
against it (``validate/time_limits.py``).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import ReadStep
from plateflow.parse.context import ParseContext
from plateflow.parse.quantities import find_durations

_LIMIT = re.compile(
    r"\b(?:within|no\s+later\s+than|not\s+(?:more|later)\s+than|no\s+more\s+than|at\s+most)"
    r"\s+(?P<time>(?:\d|an?\s|one\s|half)[^.;]*?\b(?:s|secs?|seconds?|min|mins|minutes?|h|hrs?"
    r"|hours?)\b\.?)"
    r"(?:\s*(?:of|after|from|following)\s+(?P<what>[^.;,()]+))?", re.I)
_LEAD = re.compile(r"^(?:the\s+)?(?:(?:addition|adding)\s+(?:of\s+)?)?(?:the\s+)?", re.I)


def find_time_limit(text: str) -> tuple[float, str | None] | None:
    """``(seconds, what it counts from)`` of a time limit in ``text``, or None."""
    match = _LIMIT.search(text)
    if match is None:
        return None
    durations = find_durations(match.group("time"))
    if not durations or not isinstance(durations[0].value, int | float):
        return None
    what = match.group("what")
    if what:
        what = _LEAD.sub("", " ".join(what.split())).strip() or None
    return float(durations[0].value), what


def time_limit_of_the_sentence(ctx: ParseContext, text: str, start: int) -> None:
    """Give the read of the sentence at ``start`` the time limit the sentence states."""
    reads = [d for d in ctx.drafts_at(start) if isinstance(d.step, ReadStep)]
    if len(reads) != 1 or reads[0].step.within_s is not None:
        return
    found = find_time_limit(text)
    if found is not None:
        reads[0].step.within_s, reads[0].step.within_of = found
