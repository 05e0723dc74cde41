"""A step that cites a labelled row of a pipetting table takes its volume from that row.

A kit manual keeps its steps short and puts the volumes in a scheme of its own, each row
labelled ("Line A - Glucose-free medium ...... 80 ul", "Row C: substrate  10 µL"); a step
cites the row it takes ("Add the medium to each well (Table 2, line A)", "Wash twice with
buffer (see row D, per wash)").  The steps had no volume, and the rows, read after the
procedure, became additions of their own after the read.  :func:`apply_row_citations`
gives each citing step without a volume its row's first volume and drops the steps read
from the cited rows.  The row words are in ``lexicon/row_citations.yaml``; at least two
steps must cite rows the text labels, so that one "line A" of prose changes nothing.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes

_MIN_CITATIONS = 2


@cache
def _patterns() -> tuple[re.Pattern[str], re.Pattern[str]]:
    words = "|".join(sorted(map(re.escape, map(str, lexicon("row_citations.yaml")["row_words"])),
                            key=len, reverse=True))
    row = re_compile(rf"^(?P<indent>[ \t]*)(?:{words})[ \t]+(?P<label>[A-Z]|\d{{1,2}})\b[ \t]*"
                     r"(?:[-–—:.)][ \t]*)?(?P<rest>\S.*)$", re.I)
    cite = re_compile(rf"\b(?:{words})\s+(?P<label>[A-Z]|\d{{1,2}})\b(?!\s*[-–—:]\s)", re.I)
    return row, cite


def _rows(lines: list[str]) -> dict[str, tuple[int, int, str]]:
    """Each row label -> (first line, last line, the row's text with its wrapped lines)."""
    row_pattern, _ = _patterns()
    rows: dict[str, tuple[int, int, str]] = {}
    for number, line in enumerate(lines, 1):
        match = row_pattern.match(line)
        if match is None:
            continue
        last, text = number, match.group("rest")
        margin = len(match.group("indent"))
        for later in range(number, len(lines)):  # the row's wrapped lines, indented deeper
            follow = lines[later]
            if not follow.strip() or len(follow) - len(follow.lstrip()) <= margin or \
                    row_pattern.match(follow):
                break
            last, text = later + 1, f"{text} {follow.strip()}"
        if find_volumes(text):
            rows.setdefault(match.group("label").upper(), (number, last, text))
    return rows


def apply_row_citations(ctx: ParseContext, text: str) -> None:
    """Give each step that cites a table row that row's volume (module doc)."""
    if not ctx.drafts:
        return
    _, cite = _patterns()
    citing = [(d, m.group("label").upper()) for d in ctx.drafts
              if isinstance(d.step, DispenseStep | WashStep) and d.step.volume_ul is None
              and (m := cite.search(d.span.text))]
    if len(citing) < _MIN_CITATIONS:
        return
    rows = _rows(text.split("\n"))
    cited = [(d, rows[label]) for d, label in citing if label in rows]
    if len(cited) < _MIN_CITATIONS:
        return
    spans = [(first, last) for first, last, _ in rows.values()]
    for draft in [d for d in ctx.drafts if any(a <= d.span.line <= b for a, b in spans)]:
        ctx.remove_draft(draft)  # a row read as an addition of its own
    for draft, (first, _last, row) in cited:
        volume = find_volumes(row)[0]
        draft.step.volume_ul = volume.value
        draft.step.warnings = [w for w in draft.step.warnings
                               if not w.startswith("no volume stated")]
        ctx.warn(f"line {draft.span.line}: the volume {volume.text} comes from the table row "
                 f"on line {first}")


__all__ = ["apply_row_citations"]
