"""A card's value column: lines set under the value of a "Label:   value" line are rows.

A bench card lays its steps out in two columns, the label on the left and what to do on
the right; the lines below a label often leave the label column empty and go on in the
value column::

    Then:      200 µL reagent to every column
               tap the plate to mix
               10 min at 37 °C
               read at 500 nm

Each such line starts where the value above it starts, and it states a step of its own (a
verb or a quantity first), so it is the next row of the card, not the wrapped end of the
line above: read as one paragraph, "tap the plate to mix 10 min at 37 °C" made one step of
two.  A line that goes on from the one above (after a comma, an open bracket or a word such
as "of" or "with") still joins it.
"""

from __future__ import annotations

from functools import lru_cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lines import _EDGE_PUNCT, _JOINERS, _QUANTITY_LINE
from plateflow.parse.memo import PER_TEXT
from plateflow.parse.shorthand_units import count_after_verb
from plateflow.parse.verbs import is_verb_start

_LABELLED = lazy_re(
    r"[ \t]*[A-Za-z][^:\n]{0,30}?:[ \t]+(?=\S)|"
    r"[ \t]*[A-Za-z][\w/+.-]*(?: [\w/+.-]+)?[ \t]{3,}(?=\S)")
"""The label column of a card line ("Then:   ", "Columns 3 - 12: ", "det Ab    "): its end is
where the value column starts."""

_MIN_COLUMN = 4
"""A value column this far in at least: a line indented by a space or two is a paragraph's."""


def _line_at(text: str, offset: int) -> tuple[int, str]:
    """The start and the text of the source line that holds ``offset``."""
    start = text.rfind("\n", 0, offset) + 1
    end = text.find("\n", offset)
    return start, text[start:end if end >= 0 else len(text)]


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip(" "))


def _value_column(text: str, block_start: int) -> int | None:
    """The value column of the card row a block starts on, or None when it is no card's.

    The block starts either on a labelled line (its value column), or in the value column of
    a labelled line above it, every line between them set in that column too."""
    line_start, line = _line_at(text, block_start)
    column = block_start - line_start
    label = _LABELLED.match(line)
    if label and column == _indent(line):
        return label.end()  # the block opens on a labelled line
    if column < _MIN_COLUMN or _indent(line) != column:
        return None
    return _column_above(text, line_start, column)


@lru_cache(maxsize=1)
def _walks(text: str) -> dict[tuple[int, int], int | None]:
    """The answers of :func:`_column_above` for ``text`` so far (one text's at a time)."""
    return {}


PER_TEXT.append(_walks.cache_clear)  # (the benches parse each text as if it were new)


def _column_above(text: str, line_start: int, column: int) -> int | None:
    """``column`` when the lines above the one at ``line_start`` are set in ``column`` up to a
    line labelled to end there, else None.

    Each card row asks this of the rows above it: the walk up stops at a line whose answer
    is known and leaves the answer on every line it passed, so that a card of n rows costs
    n steps, not n * n / 2 (a run of rows under one label was quadratic: 2 s at 50 kB)."""
    memo = _walks(text)
    passed = []
    found = None
    while line_start > 0:
        if (line_start, column) in memo:
            found = memo[(line_start, column)]
            break
        passed.append(line_start)
        line_start, line = _line_at(text, line_start - 1)
        if not line.strip():
            break
        label = _LABELLED.match(line)
        if label:
            found = column if label.end() == column else None
            break
        if _indent(line) != column:
            break
    for start in passed:
        memo[(start, column)] = found
    return found


def is_card_row(text: str, block_start: int, previous: str, body: str) -> bool:
    """True when ``body``, a line below the block that starts at ``block_start`` (its last line
    so far ``previous``), is the next row in that block's value column, not its wrapped end."""
    column = _indent(body)
    if column < _MIN_COLUMN or "\t" in body[:column]:
        return False
    prev = previous.rstrip()
    cur = body.strip()
    if not prev or not cur or prev.endswith((",", "-", "(", "/", "+", "&")) or \
            prev.count("(") > prev.count(")") or (not prev.endswith((")", "]")) and
                                                  _EDGE_PUNCT.sub("", prev.split()[-1].lower())
                                                  in _JOINERS):
        return False  # "... 200 µL of" / "conjugate": the line goes on
    if not (_QUANTITY_LINE.match(cur) or is_verb_start(count_after_verb(cur).lower())):
        return False
    return _value_column(text, block_start) == column
