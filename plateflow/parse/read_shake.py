"""A shake the reader does before its read: "5 s shake before the first reading".

A read's settings often list the reader's own mixing: "absorbance 405 nm, one reading
every 2 min, 5 s shake before the first reading", "read at 450 nm after shaking 10 s in
the reader", "shake 3 s before the first read".  That is a shake of the plate (its time
and speed as written) done just before the read, a step of its own in front of it (a
shake of the incubation it stood beside, or a wait, it is not).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import IncubateStep, ReadStep, ShakeStep
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_durations, find_speeds

_TIME = r"\d+(?:[.,]\d+)?\s*(?:s|secs?|seconds?|min|minutes?)\b"
_READ_NOUN = r"(?:(?:the\s+)?(?:first\s+|each\s+|every\s+)?(?:read(?:ing)?s?|measurements?))\b"
_SHAKE_WORDS = r"(?:(?:orbital|linear|double[\s-]orbital|plate|brief|short)\s+){0,2}"
_BEFORE_READ = gated(
    rf"(?:\b{_TIME}\s+(?:of\s+)?{_SHAKE_WORDS}shak(?:e|ing)\b|"
    rf"\bshak(?:e|ing)\s+(?:[\w-]+\s+){{0,3}}?(?:for\s+)?{_TIME})"
    rf"[^.;]{{0,40}}?\bbefore\s+{_READ_NOUN}|"
    rf"\bafter\s+{_SHAKE_WORDS}shaking\s+(?:for\s+)?{_TIME}",
    ("shak",), re.I)
"""The reader's shake said with its time, before the read ("5 s shake before the first
reading") or as the read's "after shaking 10 s"."""

MODAL_BEFORE_READ = lazy_re(rf"\bbefore\s+{_READ_NOUN}", re.I)
""""before the first reading": an order inside a read's settings, no descriptive "before"."""


def shake_before_the_read(ctx: ParseContext, text: str, start: int) -> None:
    """Put the shake the read sentence at ``start`` states before its read (in place)."""
    found = _BEFORE_READ.search(text)
    if found is None:
        return
    drafts = ctx.drafts_at(start)
    read = next((d for d in drafts if isinstance(d.step, ReadStep)), None)
    if read is None:
        return
    timed = [d for d in drafts if isinstance(d.step, ShakeStep) and d.step.duration_s is not None]
    if timed:  # "shake 3 s at 300 rpm before the first read" read as a shake: put it first
        for draft in timed:
            if ctx.drafts.index(draft) > ctx.drafts.index(read):
                ctx.drafts.remove(draft)
                ctx.drafts.insert(ctx.drafts.index(read), draft)
        return
    phrase = found.group(0)
    cut = phrase.lower().rfind(" before ")  # "5 s before the read" is no lead time here
    times = find_durations(phrase[:cut] if cut > 0 else phrase)
    if not times:
        return
    speeds = find_speeds(text)
    shake = ShakeStep(duration_s=times[0].value, speed_rpm=speeds[0].value if speeds else None)
    shake.span = read.span
    for draft in list(drafts):  # the loose shake or the "wait" that the phrase made
        step = draft.step
        if isinstance(step, ShakeStep) and step.duration_s is None or (
                isinstance(step, IncubateStep) and step.duration_s == times[0].value):
            ctx.remove_draft(draft)
    new = Draft(step=shake, span=read.span, clause=phrase, block=read.block)
    ctx.drafts.insert(ctx.drafts.index(read), new)
    ctx.by_start.setdefault(start, []).insert(0, new)


__all__ = ["MODAL_BEFORE_READ", "shake_before_the_read"]
