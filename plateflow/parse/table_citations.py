"""A step that cites a table whose rows were read as steps is the table's step, not another.

Kit inserts put the plate's contents in a table ("Table 2 - sample wells: rows A-H, columns
3-12, 100 µL diluted sample") and then say "Add 100 µL of each diluted sample to columns
3 to 12 as in Table 2", or only "Fill columns 1 and 2 as in Table 1".  Both the rows and
the sentence were read as additions: the wells were filled twice.  A step whose sentence
cites "Table N" is compared with the steps read from the lines between that table's
caption and the sentence: the same kind of step with the same volume (or one that gives no
volume at all) is one step; the sentence's stays where it says more (its wells), else the
table's rows stand for it, with a warning either way.
"""

from __future__ import annotations

import bisect
import re

from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.lazy import lazy_re

_CITE = lazy_re(
    r"\b(?:as\s+(?:shown\s+|given\s+|listed\s+|set\s+out\s+|laid\s+out\s+)?in|per|see|"
    r"according\s+to|following|from|using)\s+(?:the\s+)?table\s+(?P<n>\d{1,2}|[A-H])\b", re.I)
_CAPTION = lazy_re(r"^[ \t>*#|_-]*table\s+(?P<n>\d{1,2}|[A-H])\b", re.I | re.M)


def _volume(draft: Draft) -> object:
    return getattr(draft.step, "volume_ul", None)


def merge_table_citations(ctx: ParseContext, text: str) -> None:
    """Fold each step that cites a table into the steps read from that table (module doc)."""
    if "able" not in text or not ctx.drafts:
        return
    starts = [m.start() for m in re.finditer(r"\n", text)]
    captions: dict[str, int] = {}
    for match in _CAPTION.finditer(text):
        captions.setdefault(match.group("n").lower(), bisect.bisect_right(starts, match.start()))
    if not captions:
        return
    for draft in list(ctx.drafts):
        cite = _CITE.search(draft.clause) or _CITE.search(draft.span.text or "")
        if cite is None or draft not in ctx.drafts:
            continue
        caption = captions.get(cite.group("n").lower())
        if caption is None:
            continue
        # span lines count from 1; the caption's index from 0 is its line minus one
        rows = [d for d in ctx.drafts if d is not draft and caption + 1 <= d.span.line
                < draft.span.line and d.step.op == draft.step.op]
        if not rows:
            continue
        volume = _volume(draft)
        same = [d for d in rows if _volume(d) == volume] if volume is not None else rows
        if not same:
            continue
        label = f"Table {cite.group('n')}"
        if volume is None or getattr(draft.step, "target", "all") == "all":
            ctx.remove_draft(draft)  # "Fill columns 1 and 2 as in Table 1": the rows are it
            ctx.warn(f"line {draft.span.line}: the step cites {label}; the table's rows are "
                     "that step, read once")
            continue
        for row in same:  # the sentence names the wells: it stands for the table's row
            ctx.remove_draft(row)
        ctx.warn(f"line {draft.span.line}: the step tells {label}'s row again; the plate is "
                 "filled once, as the step says")
