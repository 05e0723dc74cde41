"""Time limits between steps: "read within 10 minutes of adding the stop solution".

A stopped colour fades and a kinetic signal drifts, so a kit's time limit for the read
is part of the assay.  :func:`time_limit_of_the_sentence` keeps it on the read of the
sentence (``ReadStep.within_s`` and ``within_of``); the validator checks the plan's time
against it (``validate/time_limits.py``).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep, ReadStep
from plateflow.parse.context import Draft, ParseContext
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


def without_time_limits(text: str) -> str:
    """``text`` with each time limit blanked (same length): "no later than 5 min after the
    standards" is no wait of 5 min."""
    if not any(w in text for w in ("within", "later", "more", "most")):
        return text
    return _LIMIT.sub(lambda m: " " * len(m.group(0)), text)


_ACROSS = lazy_re(r"\s*(?:across|over|throughout)\s+(?:the\s+)?(?:whole\s+|entire\s+|full\s+)?"
                  r"(?:plate|wells|columns)\b", re.I)
"""What makes a limit the spread of the addition itself: "within 60 s across the plate"."""
PROMPTLY = lazy_re(r"\bas\s+(?:fast|quickly|rapidly)\s+as\s+(?:possible|you\s+can)\b", re.I)
"""An addition asked for as fast as it can be done: "add the substrate as fast as possible"."""


def find_spread(text: str) -> float | None:
    """Seconds of "within 60 s across the plate" (first well to last of one addition)."""
    match = _LIMIT.search(text)
    if match is None or match.group("what") or not _ACROSS.match(text, match.end()):
        return None
    found = find_time_limit(match.group(0))
    return found[0] if found else None


def _start_of_the_sentence(drafts: list[Draft], text: str) -> bool:
    """Keep the sentence's spread limit or its "as fast as possible" on its last addition
    (a reaction started at once in every well); True when a spread limit was kept."""
    adds = [d for d in drafts if isinstance(d.step, DispenseStep)]
    if not adds:
        return False
    step = adds[-1].step
    if PROMPTLY.search(text):
        step.promptly = True
    spread = find_spread(text) if "within" in text.lower() else None
    if spread is None:
        return False
    if step.spread_s is None:
        step.spread_s = spread
    return True


def time_limit_of_the_sentence(ctx: ParseContext, text: str, start: int) -> None:
    """Give the read of the sentence at ``start`` the time limit the sentence states.

    Of a cycle of reads ("every 5 min for 30 min, the first read within 1 min of adding
    the substrate") the limit is the first read's: the others follow it by the cycle.
    A limit across the plate ("within 60 s across the plate") is its addition's spread.
    """
    drafts = ctx.drafts_at(start)
    if _start_of_the_sentence(drafts, text):
        return
    reads = [d for d in drafts if isinstance(d.step, ReadStep)]
    if not reads:
        # "Add 50 µL conjugate within 10 min of adding the samples": an addition's limit,
        # counted from the step it names (an addition's limit always names one)
        adds = [d for d in drafts if isinstance(d.step, DispenseStep)]
        if not adds:  # "The antibody should be added no later than ...": restated, merged
            _addition_limit(ctx, text)
            return
        found = find_time_limit(text)
        if found is not None and found[1] and adds[-1].step.within_s is None:
            adds[-1].step.within_s, adds[-1].step.within_of = found
        return
    if reads[0].step.within_s is not None:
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


_ABOUT_AN_ADDITION = lazy_re(
    r"^\W*(?:the\s+)?(?P<liquid>[\w -]{2,40}?)\s+(?:must|should|has\s+to|have\s+to|is\s+to|"
    r"are\s+to|needs?\s+to)\s+(?:go\s+in(?:to\s+the\s+wells?)?|be\s+(?:added|dispensed|"
    r"pipetted|in\s+the\s+wells?))\b", re.I)
"""A note that limits an addition: "The conjugate must go in within 10 minutes of the
samples", "the antibody should be added no later than 5 min after the standards"."""


def _addition_limit(ctx: ParseContext, text: str) -> bool:
    """Keep such a note's limit on the last addition of the liquid it names."""
    about = _ABOUT_AN_ADDITION.search(text)
    found = find_time_limit(text) if about else None
    if found is None or not found[1]:
        return False
    words = {w[:5] for w in about.group("liquid").lower().split() if len(w) > 2}
    for draft in reversed(ctx.drafts):
        step = draft.step
        if isinstance(step, DispenseStep) and words & {
                w[:5] for w in step.reagent.lower().split()}:
            if step.within_s is not None:
                return False
            step.within_s, step.within_of = found
            return True
    return False


def time_limit_of_a_note(ctx: ParseContext, text: str) -> bool:
    """ "The first read must start within 1 min of substrate addition.": a sentence about
    the read with no step of its own limits the last read before it (the first read of
    its cycle); "The conjugate must go in within 10 minutes of the samples" limits the last
    addition of the conjugate.  True when the limit was kept."""
    if not _ABOUT_THE_READ.search(text):
        return _addition_limit(ctx, text)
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
