"""A parenthesized note that opens a step: the note is an aside, the instruction is the step.

"3. (NOTE: work quickly) Add 50 µL of stop solution to every well", "- (Caution: the
reagent is corrosive) Pipette 100 µL ...": the segmenter would read the whole item as a
note because it opens with a note label, and drop the instruction.  :func:`blank_leading_notes`
turns such leading notes into spaces of the same length, so that every source offset
(and so every step's span) stays where it was, and the item reads from its instruction.
A note with nothing after it stays a note.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_LEADING_NOTES = lazy_re(
    r"(?m)^(?P<lead>[ \t]*(?:(?:\d{1,3}|[a-zA-Z])[.)][ \t]+|[-*•][ \t]+)?)"
    r"(?P<notes>(?:[(\[][ \t]*(?:notes?|nb|n\.b\.|caution|important|tip|hint|warning|"
    r"attention|remark)\b[^()\[\]\n]*[)\]][ \t]*)+)"
    r"(?=[A-Za-z])", re.I)


def blank_leading_notes(text: str) -> str:
    """``text`` with each line's opening "(Note: ...)" asides blanked when an instruction
    follows them on the same line (same length: offsets are unchanged)."""
    if "(" not in text and "[" not in text:
        return text
    return _LEADING_NOTES.sub(
        lambda m: m.group("lead") + " " * len(m.group("notes")), text)
