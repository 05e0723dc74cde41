"""A step table that a numbered procedure tells again is one run of the plate, not two.

Kit inserts and worksheets put a quick-reference table of the steps ("Step | Reagent | Volume |
Time") above or below the detailed procedure.  Read both and the plate would be filled and
washed twice.  When the table's steps and the other steps of the text are the same run (the
same kinds of step with the same volumes, mostly in the same order, and the two not
interleaved), the table's steps are dropped with a warning and the procedure's kept: it says
more (covers, darkness, how to wash).  A table that is the whole protocol, or one whose steps
differ from the prose, stays.  A summary section ("SUMMARY OF ASSAY PROCEDURE", "Assay at a
glance", often drawn in a box) that tells the run again in short lines is such a table too.
"""

from __future__ import annotations

from difflib import SequenceMatcher

from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.section_headings import SUMMARY_WORDS
from plateflow.parse.segment import Sentence

_SAME_RUN = 0.6
"""How alike the two step lists must be (difflib ratio of their (op, volume) signatures)."""
_FEWEST = 3
"""Fewer steps than this on either side is no run told twice."""


def _signature(drafts: list[Draft], ops_only: bool = False) -> list[tuple[str, float | None]]:
    """(op, volume) per draft; the op alone for a summary, whose short lines ("wash x2 ->
    100 uL from plate A") often lose or garble a volume that the procedure states, and
    leave out the auxiliary steps (:data:`_AUXILIARY`)."""
    return [(d.step.op, None if ops_only else getattr(d.step, "volume_ul", None))
            for d in drafts if not (ops_only and d.step.op in _AUXILIARY)]


_AUXILIARY = frozenset({"lid", "hand", "remove", "shake", "pause", "mix"})
"""Steps a summary leaves out (a cover, a blot, the emptying before a wash, a tap): compared
op by op, only the steps that carry the run are matched."""


def summary_starts(sentences: list[Sentence]) -> frozenset[int]:
    """Where the sentences under a summary heading start: a retelling of the run, which no
    plan of the text's plates (``plates.plate_plan``) reads either."""
    return frozenset(s.start for s in sentences if s.heading and SUMMARY_WORDS.search(s.heading))


def drop_restated_table(ctx: ParseContext, sentences: list[Sentence]) -> None:
    """Drop the drafts of a step table that the rest of the text tells again (module doc)."""
    rows = {s.start for s in sentences if s.kind == "table"}
    summary = summary_starts(sentences)
    rows |= summary
    if not rows:
        return
    table = [d for d in ctx.drafts if d.span.start in rows]
    prose = [d for d in ctx.drafts if d.span.start not in rows]
    if len(table) < _FEWEST or len(prose) < _FEWEST:
        return
    table_span = (min(d.span.start for d in table), max(d.span.start for d in table))
    if any(table_span[0] < d.span.start < table_span[1] for d in prose):
        return  # interleaved: the table is part of the one procedure
    told = all(d.span.start in summary for d in table)  # a summary section, no table
    if SequenceMatcher(None, _signature(table, told), _signature(prose, told)).ratio() \
            < _SAME_RUN:
        return
    lines = sorted(d.span.line for d in table)
    for draft in table:
        ctx.remove_draft(draft)
    what = "a summary" if told else "a table"
    ctx.warn(f"lines {lines[0]}-{lines[-1]}: {what} of the steps that the procedure "
             "tells again; the plate is run once, by the procedure's steps")
