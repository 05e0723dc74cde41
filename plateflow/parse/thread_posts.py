"""A thread of numbered posts ("1/ ...", "2/ ...", "3/7 ..."): the numbers are no words of it.

A protocol posted as a thread numbers each post at its start, "1/", "2/" or "2/9" (post 2 of
9), and a post is a short paragraph of prose, not an instruction of a numbered list: it may
describe, warn, make a reagent and add to the plate in one breath.  Left in, the number was
read as a word of the post's first sentence ("5/ Then 5 µL of standard" added "5/").
:func:`blank_post_numbers` blanks the numbers (spaces for characters, so spans and line
numbers stay valid) where at least three lines start with one and they count up from 1;
the posts are read as the paragraphs they are.  A "1/2" or "3/4" alone (a dilution, a
fraction at a line's start) is no thread.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_MIN_POSTS = 3
_POST = lazy_re(r"^(?P<mark>[ \t]*(?P<n>\d{1,2})/(?:\d{1,2}|n)?)(?=[ \t]+\S)", re.M)
"""A post's number at a line's start (``re.M``): "3/ ", "3/9 ", "3/n "."""


def blank_post_numbers(text: str) -> str:
    """``text`` with the numbers of a thread's posts blanked (module doc); ``text`` itself
    when fewer than three lines start with a post number or the numbers do not count up."""
    if "/" not in text:
        return text
    marks = list(_POST.finditer(text))
    numbers = [int(m.group("n")) for m in marks]
    if len(marks) < _MIN_POSTS or numbers != list(range(1, len(marks) + 1)):
        return text
    for mark in marks:
        start, end = mark.span("mark")
        text = text[:start] + " " * (end - start) + text[end:]
    return text
