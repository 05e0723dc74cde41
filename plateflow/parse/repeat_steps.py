"""A repeat that names steps but is not one more round of them.

Robot texts write plate work column by column: "Aspirate 100 µL from the wells of column
1. Repeat step 29 for all columns." (or, naming no step, "it repeats that for columns 2, 3,
... 11": the last addition) is one emptying of every column, not a second
emptying of column 1; "Repeat step 5 for rows B-H" moves the same work to other wells.
And "Repeat steps 31-34 for a total of 4 washes" sets how many washes those steps make,
it does not add one more round to a count the text already gave.

:func:`repeat_in_place` applies both to the drafts of the named steps (by their list
items, :func:`~plateflow.parse.references.note_step_number`) and says whether the clause
was such a repeat.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep, RemoveStep, TransferStep, WashStep
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_repeats
from plateflow.parse.references import _STEP_RANGE, step_range_blocks
from plateflow.parse.wells import line_wells

_STEPS = _STEP_RANGE  # "steps 31-34", "steps 3.1-3.3"
_EVERY_LINE = lazy_re(
    r"\bfor\s+(?:all|each|every)\s+(?:of\s+the\s+)?(?:other\s+|remaining\s+)?"
    r"(?:columns?|rows?|wells?|strips?)\b|\bfor\s+the\s+(?:whole|entire|full)\s+plate\b|"
    r"\bfor\s+(?:the\s+)?(?:remaining|other|rest\s+of\s+the)\s+(?:columns?|rows?|wells?|strips?)\b"
    r"|\bacross\s+the\s+(?:whole\s+|entire\s+)?plate\b", re.I)
_FOR_LINES = lazy_re(r"\bfor\s+(?P<lines>(?:columns?|rows?|wells?)\s+[^;,()]+)", re.I)


def _named_drafts(ctx: ParseContext, clause: str, block: int) -> list[Draft]:
    match = _STEPS.search(clause)
    if match is None:
        return []
    named = step_range_blocks(ctx, match)
    blocks = set(named or [None])
    if None in blocks or block in blocks:
        return []
    return [d for d in ctx.drafts if d.block in blocks]


_SAME_ELSEWHERE = lazy_re(
    r"\b(?:repeat(?:s|ed)?|do(?:es)?\s+the\s+same|same\s+again)\b(?:\s+(?:that|this|it|the\s+same|"
    r"the\s+(?:step|transfer|dispense|addition)))?\s+(?:for|with|in|across)\s+(?:the\s+)?"
    r"(?:columns?|rows?)\b", re.I)
"""A repeat that names no step but other lines of the plate: "it repeats that for columns 2,
3, ... 11", "Repeat for rows B-H", "this is repeated for columns 7 to 12": the last addition again,
well by well, in those lines."""


def _last_addition(ctx: ParseContext, clause: str) -> list[Draft]:
    if _STEPS.search(clause) or not _SAME_ELSEWHERE.search(clause):
        return []
    last = next((d for d in reversed(ctx.drafts) if not isinstance(d.step, RemoveStep)), None)
    if last is None or not isinstance(last.step, DispenseStep | TransferStep) or \
            not isinstance(getattr(last.step, "target", None), list):
        return []
    return [last]


def _is_wash(drafts: list[Draft]) -> bool:
    steps = [d.step for d in drafts]
    return any(isinstance(s, WashStep) for s in steps) or any(
        isinstance(s, DispenseStep) and "wash" in s.reagent.lower() for s in steps) and any(
        isinstance(s, RemoveStep) for s in steps)


def repeat_in_place(ctx: ParseContext, clause: str, block: int) -> bool:
    """Apply "repeat step N for all columns" / "repeat steps N-M for a total of K washes".

    True when ``clause`` was one of them (it then adds no step of its own).
    """
    drafts = _named_drafts(ctx, clause, block) or _last_addition(ctx, clause)
    if not drafts:
        return False
    every = _EVERY_LINE.search(clause)
    lines = None if every else _FOR_LINES.search(clause)
    wells = line_wells(lines.group("lines"), ctx.grid) if lines else []
    if every or wells:
        for draft in drafts:
            step = draft.step
            if not isinstance(getattr(step, "target", None), list):
                continue  # a step for a layout group already reaches its wells
            if every:
                step.target = "all"
            else:
                step.target = list(dict.fromkeys([*step.target, *wells]))
        return True
    totals = [h for h in find_repeats(clause) if h.role == "total"]
    if totals and _is_wash(drafts):
        first = next(d for d in drafts if isinstance(d.step, WashStep | DispenseStep))
        first.total, first.extra_repeats, first.more = int(totals[0].value), 0, 0
        return True
    return False
