"""A description above the procedure is its summary, not a second run of the plate.

Robot protocol pages and app notes open with "Description" (or "About", "Overview",
"Synopsis") that tells the whole run in prose ("the plate is washed 3 times and 100 µL
conjugate is added ... the robot then adds TMB") and give the steps again under a later
heading ("Process", "Protocol Steps", "Procedure").  Read both and the plate would be
washed and filled twice.  :func:`summary_lines` finds the lines of such a summary: from a
summary-like heading to a later procedure heading with list items under it (or three or more
list items after it, under the headings of its parts).  Without such a procedure the
description is the protocol and stays.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.section_headings import SUMMARY_HEADING as _SUMMARY
from plateflow.parse.segment import Segmented

_PROCEDURE = lazy_re(r"\b(?:process|procedure|protocol\s+steps|steps|method|workflow|"
                     r"instructions|(?:detailed|full|complete)\s+protocol)\b|^\W*protocol\W*$",
                     re.I)


def summary_lines(segmented: Segmented) -> tuple[int, int] | None:
    """The source lines ``[first, last)`` of a summary above a procedure list, or None.

    The summary runs from its heading to the procedure heading; a label line inside it
    ("Links:") does not end it.
    """
    headings = segmented.headings
    for index, (line, text) in enumerate(headings):
        if not _SUMMARY.match(text):
            continue
        for later_line, later in headings[index + 1:]:
            if not _PROCEDURE.search(later) or _SUMMARY.match(later):
                continue
            # list items under the procedure heading, or under the headings of its parts
            # ("FULL PROCEDURE" / "Reagent preparation" / "Assay": 1. 2. 3. ...)
            items = [s for s in segmented.sentences if s.kind == "list" and s.line > later_line]
            if any(s.heading == later for s in items) or len(items) >= 3:
                return line, later_line
        return None
    return None
