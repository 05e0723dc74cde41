"""A table of volumes keyed by the procedure's step labels gives those steps their volumes.

In-house protocols keep the procedure short ("b) Block with blocking buffer, 90 min") and put
the volumes in a table of their own, often after the steps ("Table 1. Volumes per well",
one row per step: "b   blocking buffer   200 µL", "a,c,e   wash buffer   300 µL").  The rows
were read as additions of their own and the steps had no volume.  A table whose rows start
with labels the procedure's items carry (``a)``, ``2.``, ``Step 3:``) is such a table: each
row's volume goes to the step of that item that has none (a wash for a wash liquid, else an
addition), and the steps read from the rows are dropped; a row whose label no item carries
leaves the table as it was read.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_volumes

# an item's label at the start of a line: "a)", "(b)", "3.", "Step 4:"
_ITEM = lazy_re(r"^[ \t]*(?:step[ \t]+)?\(?(?P<label>[a-z]|\d{1,2})[).:][ \t]+\S", re.I)
# a table row's first cell: one label or several ("a,c,e", "a, c and e", "2-4", "3/5"), bare
# or in a markdown row ("| 1, 3 | wash buffer | 300 µL |")
_LABEL = r"(?:[a-z]|\d{1,2})"
_ROW_LABELS = lazy_re(
    rf"^[ \t]*(?:\|[ \t]*)?(?:step[ \t]+)?"
    rf"(?P<labels>{_LABEL}(?:[ \t]*(?:,|/|&|\+|-|–|and)[ \t]*{_LABEL})*)"
    r"(?:[ \t]{2,}|\t|[ \t]*\|[ \t]*)(?P<rest>\S.*)$", re.I)
_HEADER = lazy_re(r"^[ \t|]*step\b.*\bvol", re.I)
# what the lines above a run of rows must say for it to be a table of the steps' volumes
_TITLE = lazy_re(r"\btables?\b|\bvolumes?\b|\bsteps?\b", re.I)
_WASH_LIQUID = lazy_re(r"\bwash", re.I)
_WORD = lazy_re(r"[a-z][a-z0-9]{2,}", re.I)
_RULE = lazy_re(r"^[ \t|:+=_-]*$")  # a header's underline
# the first header cell of a table keyed by steps ("Column | Liquid | Volume" is a plate's)
_STEP_CELL = lazy_re(r"^(?:steps?|no\.?|nr\.?|#|items?)$", re.I)
_CELL_SPLIT = lazy_re(r"[ \t]*\|[ \t]*|[ \t]{2,}|\t")


def _labels(cell: str) -> list[str]:
    """The labels a row's first cell names, a range "b-d" spelled out."""
    out: list[str] = []
    for part in re.split(r"[ \t]*(?:,|/|&|\+|\band\b)[ \t]*", cell.lower()):
        ends = re.split(r"[ \t]*[-–][ \t]*", part.strip())
        if len(ends) == 2 and ends[0].isdigit() == ends[1].isdigit():
            lo, hi = (int(e) if e.isdigit() else ord(e) for e in ends)
            out += [str(v) if ends[0].isdigit() else chr(v) for v in range(lo, hi + 1)]
        elif part.strip():
            out.append(part.strip())
    return out


def _items(lines: list[str]) -> dict[str, tuple[int, int]]:
    """Each item label -> its 1-based first and last line (to the next item or blank line)."""
    items: dict[str, tuple[int, int]] = {}
    open_label = ""
    for number, line in enumerate(lines, 1):
        match = _ITEM.match(line)
        if match:
            open_label = match.group("label").lower()
            if open_label in items:  # a second list with the same labels: not one procedure
                return {}
            items[open_label] = (number, number)
        elif not line.strip():
            open_label = ""
        elif open_label:
            items[open_label] = (items[open_label][0], number)
    return items


Row = tuple[int, list[str], str]


def _titled(lines: list[str], first: int) -> bool:
    """Whether a caption or header names a table, volumes or steps just above line ``first``,
    and a header row, if any, heads its first column with the step (not a column or well)."""
    above = [line for line in lines[max(0, first - 5):first - 1]
             if line.strip() and not _RULE.match(line)][-3:]
    if not above:
        return False
    cells = [c for c in _CELL_SPLIT.split(above[-1].strip()) if c]
    if len(cells) >= 2 and not _STEP_CELL.match(cells[0]):
        return False
    return any(_TITLE.search(line) for line in above)


def _agrees(rest: str, labels: list[str], lines: list[str],
            items: dict[str, tuple[int, int]]) -> bool:
    """Whether the row's liquid is named in the lines of each item it labels (a stem shared).

    An overview table numbers its own steps ("2 | Wash | 3 x 300 µL" beside a procedure
    whose step 2 is an incubation): its rows do not say what the items say.
    """
    row = {w.lower()[:5] for w in _WORD.findall(rest)}
    for label in labels:
        first, last = items[label]
        said = {w.lower()[:5] for w in _WORD.findall(" ".join(lines[first - 1:last]))}
        if not row & said:
            return False
    return True


def _rows(lines: list[str], items: dict[str, tuple[int, int]]) -> list[Row]:
    """The rows (line, labels, rest of the row) of each titled run of label-keyed rows.

    A row gives a volume and only labels the procedure's items carry, outside those items;
    two such rows in a row under a caption or header make a table.
    """
    found: list[Row] = []
    run: list[Row] = []
    for number, line in enumerate(lines + [""], 1):
        match = _ROW_LABELS.match(line)
        labels = _labels(match.group("labels")) if match else []
        inside = any(first <= number <= last for first, last in items.values())
        if (match and labels and not inside and all(label in items for label in labels)
                and find_volumes(match.group("rest"))):
            run.append((number, labels, match.group("rest")))
            continue
        if _HEADER.match(line) and not run:
            continue
        agreeing = sum(_agrees(rest, labels, lines, items) for _n, labels, rest in run)
        if len(run) >= 2 and 2 * agreeing > len(run) and _titled(lines, run[0][0]):
            found += run
        run = []
    return found


def _target(drafts: list[Draft], span: tuple[int, int], wash: bool) -> Draft | None:
    """The step of the item's lines without a volume: a wash for a wash liquid, else an addition."""
    open_steps = [d for d in drafts if span[0] <= d.span.line <= span[1]
                  and isinstance(d.step, (DispenseStep, WashStep)) and d.step.volume_ul is None]
    kinds = (WashStep, DispenseStep) if wash else (DispenseStep, WashStep)
    for kind in kinds:
        for draft in open_steps:
            if isinstance(draft.step, kind):
                return draft
    return None


def apply_step_volume_tables(ctx: ParseContext, text: str) -> None:
    """Give each labelled step its volume from a table keyed by step labels (module doc)."""
    if not ctx.drafts or not re.search(r"[µu]l|ml", text, re.I):
        return
    lines = text.split("\n")
    items = _items(lines)
    if len(items) < 3:
        return
    rows = _rows(lines, items)
    if not rows:
        return
    row_lines = {number for number, _labels_, _rest in rows}
    for draft in [d for d in ctx.drafts if d.span.line in row_lines]:
        ctx.remove_draft(draft)  # the row was read as an addition of its own
    for number, labels, rest in rows:
        volumes = find_volumes(rest)
        volume = volumes[-1].value
        for label in labels:
            draft = _target(ctx.drafts, items[label], bool(_WASH_LIQUID.search(rest)))
            if draft is None:
                continue
            draft.step.volume_ul = volume
            draft.step.warnings = [w for w in draft.step.warnings
                                   if not w.startswith("no volume stated")]
            ctx.warn(f"line {draft.span.line}: the volume {volumes[-1].text} comes from the "
                     f"table row of step {label} (line {number})")
