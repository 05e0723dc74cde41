"""A step table that a numbered procedure tells again is one run of the plate, not two.

Kit inserts and worksheets put a quick-reference table of the steps ("Step | Reagent | Volume |
Time") above or below the detailed procedure.  Read both and the plate would be filled and
washed twice.  When the table's steps and the other steps of the text are the same run (the
same kinds of step with the same volumes, mostly in the same order, and the two not
interleaved), the table's steps are dropped with a warning and the procedure's kept: it says
more (covers, darkness, how to wash).  A table that is the whole protocol, or one whose steps
differ from the prose, stays.
"""

from __future__ import annotations

from difflib import SequenceMatcher

from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.segment import Sentence

_SAME_RUN = 0.6
"""How alike the two step lists must be (difflib ratio of their (op, volume) signatures)."""
_FEWEST = 3
"""Fewer steps than this on either side is no run told twice."""


def _signature(drafts: list[Draft]) -> list[tuple[str, float | None]]:
    return [(d.step.op, getattr(d.step, "volume_ul", None)) for d in drafts]


def drop_restated_table(ctx: ParseContext, sentences: list[Sentence]) -> None:
    """Drop the drafts of a step table that the rest of the text tells again (module doc)."""
    rows = {s.start for s in sentences if s.kind == "table"}
    if not rows:
        return
    table = [d for d in ctx.drafts if d.span.start in rows]
    prose = [d for d in ctx.drafts if d.span.start not in rows]
    if len(table) < _FEWEST or len(prose) < _FEWEST:
        return
    table_span = (min(d.span.start for d in table), max(d.span.start for d in table))
    if any(table_span[0] < d.span.start < table_span[1] for d in prose):
        return  # interleaved: the table is part of the one procedure
    if SequenceMatcher(None, _signature(table), _signature(prose)).ratio() < _SAME_RUN:
        return
    lines = sorted(d.span.line for d in table)
    for draft in table:
        ctx.remove_draft(draft)
    ctx.warn(f"lines {lines[0]}-{lines[-1]}: a table of the steps that the procedure "
             "tells again; the plate is run once, by the procedure's steps")
