"""The marks that open a list item: "1.", "2)", "- ", "a)", "IV.", "Step 3:", "B3." ...

One pattern for the segmenter and every stage that asks whether a line is an item."""

from __future__ import annotations

from plateflow.parse.lazy import lazy_re

_LIST_MARK = lazy_re(
    r"^(?P<indent>\s*)(?P<mark>[-*•·▪◦‣–+](?=\s|\d)|\d{1,3}(?:\.\d{1,3})*[.)]?(?=\s{2,}|\t)|"
    r"\d{1,3}(?:\.\d{1,3})+\.?(?=\s)|\d{1,3}[.)|](?=\s)|\(\d{1,3}\)|\[\d{1,3}\](?=\s)|#\.(?=\s)|"
    r"\d{1,3}(?=\s{2,}|\t)|[A-Z]\.\d{1,2}\.?(?=\s)|"  # ("D.1 ...": a lettered part's step)
    # ("B3. With the multichannel ...": a worksheet's part letter and step number; a sentence
    # follows, as no well's label does)
    r"[A-Z]\d{1,2}\.(?=[ \t]+(?:[A-Z][a-z]|[(\[]))|"
    r"\(?[a-hA-H][.)](?=\s)|\(?(?:i{1,3}|iv|vi{0,3}|ix|xi{0,3}|xiv|xvi{0,3}|xix|xx)[.)](?=\s)|"
    # upper-case roman numbers, as an answer key or an SOP counts ("IV.", "XII)")
    r"\(?(?:I{1,3}|IV|VI{0,3}|IX|XI{0,3}|XIV|XVI{0,3}|XIX|XX)[.)](?=\s)|(?:step|STEP|Step)\s*\d{1,3}\s*[.:)-]?)"
    r"\s*"
)


ITEM_LINE = lazy_re(r"^[ \t]*(?:[-*•–·+]|\(?(?:\d{1,2}|[a-zA-Z])[.)])[ \t]+\S")
"""A plain list item's first line (a bullet, or a number or letter with its dot or bracket),
for the whole-text passes that look at lists before the segmenter's finer ``_LIST_MARK``:
where a preparation list ends, an outline's items, the drafts above an agreed list."""
