"""An outline pasted as text (slides, a mind map, a word processor's outline view): its
indentation by tabs is its only structure.

    Reagents (bench, before the plate)
    <tab>BSA standards 0-25 ug/mL
    <tab><tab>Make fresh from the ampoule
    Plate steps
    <tab>75 ul standard or sample per well
    <tab>+ 75 ul dye reagent
    <tab>Incubate 5 min RT

Such a text has no bullets and no full stops: its lines ran together into one sentence (the
plate's labware, a volume and the next item's volume), and the group titles ("Plate steps",
"Common mistakes") were no headings, so nothing ended the bench section above the plate's.
:func:`outline_as_list` writes each item as a bullet at its own depth and each top-level line
that has items under it as a markdown heading.  Only a text that looks like an outline is
changed: several tab-indented items, at least two titles over them, and short lines (prose
with a tab before each paragraph wraps at the page's width and has no titles).
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.list_marks import ITEM_LINE

_TABBED = lazy_re(r"^(?P<tabs>\t+)(?P<body>\S.*)$")
_MIN_ITEMS = 4
_MIN_TITLES = 2
_SHORT = 60
"""An outline's lines are phrases: prose wraps at 70 to 80 characters."""


def _depth(line: str) -> int:
    match = _TABBED.match(line)
    return len(match.group("tabs")) if match else 0


def _titles(lines: list[str]) -> list[int]:
    """The top-level lines that have tab-indented lines under them (after the first line,
    which is the title of the whole text)."""
    first = next((n for n, line in enumerate(lines) if line.strip()), 0)
    return [n for n, line in enumerate(lines[:-1]) if n > first and line.strip()
            and not line[0].isspace() and _depth(lines[n + 1]) > 0]


def outline_as_list(text: str) -> str:
    """``text`` with a tab-indented outline written as headings over bullets."""
    if "\n\t" not in text:
        return text  # (most texts)
    lines = text.split("\n")
    items = [line for line in lines if _TABBED.match(line)]
    titles = _titles(lines)
    if len(items) < _MIN_ITEMS or len(titles) < _MIN_TITLES:
        return text
    lengths = sorted(len(line.strip()) for line in items)
    if lengths[len(lengths) // 2] > _SHORT or any(len(lines[n]) > _SHORT for n in titles):
        return text  # paragraphs with a tab at their first line, not an outline
    for n in titles:
        if not re.search(r"[:?!.]\s*$", lines[n]):
            lines[n] = "## " + lines[n].strip()
    for n, line in enumerate(lines):
        match = _TABBED.match(line)
        if match is None:
            continue
        body = match.group("body")
        if ITEM_LINE.match(body) and body[0] != "+" or body[0].islower():
            # a bullet of its own, or the wrapped end of the item above ("+ 75 ul dye" is an
            # item of the outline: the segmenter reads a "+" before a number as a sum going on)
            continue
        lines[n] = f"{match.group('tabs')}- {body}"
    return "\n".join(lines)


__all__ = ["outline_as_list"]
