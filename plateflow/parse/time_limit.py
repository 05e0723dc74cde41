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
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_durations

_LIMIT = lazy_re(
    r"\b(?:within|no\s+later\s+than|not\s+(?:more|later)\s+than|no\s+more\s+than|at\s+most)"
    r"\s+(?P<time>(?:\d|an?\s|one\s|half)[^.;]*?\b(?:s|secs?|seconds?|min|mins|minutes?|h|hrs?"
    r"|hours?)\b\.?)"
    r"(?:\s*(?:of|after|from|following)\s+(?P<what>[^.;,()]+))?", re.I)
_LEAD = lazy_re(r"^(?:the\s+)?(?:(?:addition|adding)\s+(?:of\s+)?)?(?:the\s+)?", re.I)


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
    """Give the read of the sentence at ``start`` the time limit the sentence states.

    Of a cycle of reads ("every 5 min for 30 min, the first read within 1 min of adding
    the substrate") the limit is the first read's: the others follow it by the cycle.
    """
    reads = [d for d in ctx.drafts_at(start) if isinstance(d.step, ReadStep)]
    if not reads or reads[0].step.within_s is not None:
        return
    found = find_time_limit(text)
    if found is not None:
        reads[0].step.within_s, reads[0].step.within_of = found


_ABOUT_THE_READ = lazy_re(
    r"^\W*(?:the\s+)?(?:(?:first|initial|1st)\s+)?(?:plate\s+)?(?:read(?:ing)?s?|"
    r"measurements?|kinetic\s+reads?|reading\s+of\s+the\s+plate)\b"
    r"|^\W*(?:the\s+)?plate\s+(?:must|should|has\s+to|is\s+to)\s+be\s+read\b"
    r"|^\W*(?:start|begin)\s+(?:the\s+)?(?:first\s+)?(?:read|reading|measurement)s?\b",
    re.I)


def time_limit_of_a_note(ctx: ParseContext, text: str) -> bool:
    """ "The first read must start within 1 min of substrate addition.": a sentence about
    the read with no step of its own limits the last read before it (the first read of
    its cycle).  True when the limit was kept."""
    if not _ABOUT_THE_READ.search(text):
        return False
    found = find_time_limit(text)
    if found is None:
        return False
    reads = [d for d in ctx.drafts if isinstance(d.step, ReadStep)]
    if not reads:
        return False
    last = reads[-1]
    first = next(d for d in reads if d.span.start == last.span.start)  # the cycle's first read
    if first.step.within_s is not None:
        return False
    first.step.within_s, first.step.within_of = found
    return True
