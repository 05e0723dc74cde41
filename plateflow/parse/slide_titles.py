"""Slide titles of a presentation pasted as text ("Slide 7 - Antigen + block", "Slide 9:
Develop") are the headings of the lines under them, as a markdown heading would be.

A slide deck pasted into a protocol keeps each slide's number and title on a line of its
own.  Read as a line, the title's words were read as steps ("Antigen + block": a blocking
addition, "Develop": a wait) and the sections it names ("Prep (bench)", "Controls") did not
count.  :func:`slide_titles_as_headings` writes each such line as a markdown heading of its
title, padded to the line's length, so the offsets of the text stay true.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_SLIDE_TITLE = lazy_re(
    r"(?im)^[ \t]*(?:slide|folie|diapositive|diapositiva)[ \t]+\d{1,3}[ \t]*(?:[-–—:.|][ \t]*)+"
    r"(?P<title>[^\n]{1,80}?)[ \t]*$")
"""A slide's number and its title ("Slide 4 - Filter-plate dot ELISA", "Slide 9: Develop")."""


def slide_titles_as_headings(text: str) -> str:
    """``text`` with each slide-title line as a markdown heading of the title."""
    if not re.search(r"(?i)\b(?:slide|folie|diapositiv[ea])\s+\d", text):
        return text  # (most texts)
    titles = list(_SLIDE_TITLE.finditer(text))
    if len(titles) < 2:
        return text  # one "Slide 3: ..." is a reference to a talk, not a pasted deck
    return _SLIDE_TITLE.sub(lambda m: f"## {m.group('title')}".ljust(len(m.group(0))), text)


__all__ = ["slide_titles_as_headings"]
