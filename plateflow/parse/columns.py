"""Two PDF columns merged line by line: each line holds a line of the left column, then a line
of the right one ("3. Incubate on a plate shaker for Calibrator 0 are ready for use." /
"2 hours at room temperature. controls with 0.5 mL water.").  Read so, the procedure's
sentences are cut by the other column's words, and the other column's remarks ("Mix gently;
stable for 4 weeks at 2-8 °C") read as steps.

:func:`split_columns` finds such a text by its numbered headings in mid-line ("9. TEST
PROCEDURE  7. REAGENT PREPARATION", "... buffer 1x per  8. SPECIMEN COLLECTION"), cuts each
line where the right column starts, and writes the left column first, then the right one.
Where a line's cut falls is read from the column's width (the left parts of full lines, cut
at a run of spaces, have about the same length) and the words at the cut: a sentence that
ends before a lower-case word the right column goes on with ("... temperature. buffer 1x."),
or a capital that opens the right column after a word that ends the left one ("... with
Serum or EDTA plasma").
"""

from __future__ import annotations

from plateflow.parse.lazy import lazy_re

_MID_HEADING = lazy_re(r"(?m)(?<=\S)[ \t]+(\d{1,2}\.[ \t]*[A-Z][A-Z&/-]{2,}(?:[ \t]+[A-Z&/-]{2,})*)"
                       r"[ \t]*$")
"""A numbered heading in capitals that ends a line after other text: the right column's."""
_HEADING_START = lazy_re(r"(?m)[ \t]\d{1,2}\.[ \t]*[A-Z][A-Z&/-]{2,}(?:[ \t]+[A-Z&/-]{2,})*"
                         r"[ \t]*$")
"""The same heading found from the space before its number (a line's own heading at its start
is no match: a kit manual's "4. REAGENT PREPARATION")."""


def _mid_line(text: str, at: int) -> bool:
    """True when a space and other text of the same line stand before ``at``."""
    line_start = text.rfind("\n", 0, at) + 1
    return at > line_start + 1 and text[at - 1] in " \t" and bool(text[line_start:at].strip())


_GAP = lazy_re(r"[ \t]{2,}")
_SPACE = lazy_re(r"[ \t]")
_ENDS_SENTENCE = frozenset(".:;!?")


def split_columns(text: str) -> str:
    """``text`` with a merged two-column stretch written column by column (else unchanged)."""
    if text.count(". ") < 4 or "\n" not in text:
        return text
    headings = [m for m in _HEADING_START.finditer(text) if _mid_line(text, m.start() + 1)]
    if len(headings) < 2:
        return text
    lines = text.split("\n")
    first = text.count("\n", 0, headings[0].start())  # the stretch opens on this line
    # ... and ends at the first blank line after its last heading (a page's columns hold
    # none; the text below a blank line may be one column again)
    last = text.count("\n", 0, headings[-1].start())
    end = next((i for i in range(last, len(lines)) if not lines[i].strip()), len(lines))
    width = _width(lines[first:end])
    if width is None:
        return text
    lefts: list[str] = []
    rights: list[str] = []
    for line in lines[first:end]:
        cut = _cut(line, width)
        if cut is None:
            lefts.append(line.rstrip())
            continue
        lefts.append(line[:cut].rstrip())
        rights.append(line[cut:].strip())
    if not rights:
        return text
    return "\n".join(lines[:first] + lefts + [""] + rights + lines[end:])


def _width(lines: list[str]) -> tuple[float, int] | None:
    """The left column's width, from the left parts of lines cut at a run of spaces: their
    median and their longest; None when no line shows it."""
    lefts = sorted(gap.start() for line in lines
                   if (gap := _GAP.search(line.rstrip())) is not None
                   and gap.start() >= 25 and line[:gap.start()].strip())
    if not lefts:
        return None
    middle = len(lefts) // 2
    median = lefts[middle] if len(lefts) % 2 else (lefts[middle - 1] + lefts[middle]) / 2
    return median, lefts[-1]


def _cut(line: str, width: tuple[float, int]) -> int | None:
    """Where the right column starts on ``line``, or None when the line is the left's only."""
    center, longest = width
    body = line.rstrip()
    heading = _MID_HEADING.search(body)
    if heading is not None:
        return heading.start(1)
    gap = _GAP.search(body)
    if gap is not None and body[:gap.start()].strip() and gap.start() <= longest + 4:
        return gap.end()
    if len(body) <= longest + 4:
        return None
    low, high = center - 8, longest + 3
    spaces = [m.start() for m in _SPACE.finditer(body) if 3 <= m.start() <= high]
    # a sentence ends, the right column goes on in lower case: "... temperature. buffer 1x"
    for at in reversed(spaces):
        if body[at - 1] in _ENDS_SENTENCE and body[at + 1:at + 2].islower():
            return at + 1
    in_width = sorted((at for at in spaces if at >= low), key=lambda at: abs(at - center))
    # a capital opens the right column: "... plate washer with Serum or EDTA plasma"; of two,
    # the cut nearer the column's usual width
    for at in in_width:
        if body[at + 1:at + 2].isupper():
            return at + 1
    return in_width[0] + 1 if in_width else None
