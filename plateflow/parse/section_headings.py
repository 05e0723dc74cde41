"""A numbered or bare line that names a section by its action noun is a heading, not a step.

"3. Read-out (day 3)", "2. Washing", "Incubation with primary antibody", "Day 2 - Blocking"
stand above the steps that do the work ("Add 100 µL TMB ...", "Read at 450 nm").  Read
as steps they add a read, a wash or an incubation of their own (a wash heading above
"Wash 3 times" made 4 washes).  A line is such a heading when

* it is short (at most 6 words once a day note is taken off), with no quantity (no digit
  outside the day note) and no sentence end;
* it is in noun form: no verb at all ("Detection") or an action noun ("Washing",
  "Incubation and reading", "Read-out") - never an imperative ("Wash the plate");
* a day note ("(day 3)", "- Day 2", "Day 1:") marks it, or the line under it is a step
  that says the action itself (a verb, or a sub-item "3.1", "a)", a bullet).

A numbered "5. Washing" followed by "6. Add substrate" is a terse step of a condensed
list and stays one; so does "Blocking" followed by its details ("200 µL, 1 h").
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from typing import Any

from plateflow.parse.labware import is_labware, strip_fronted_instrument
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_durations, find_temperatures, find_volumes
from plateflow.parse.verbs import clause_verb

_DAY_NOTE = lazy_re(
    r"\s*\(\s*(?:day|tag|jour|d[ií]a)\s*\d{1,2}\b[^()]{0,20}\)\s*|"
    r"\s*[-–—:,]\s*(?:day|tag|jour|d[ií]a)\s*\d{1,2}\b\s*$|"
    r"^\s*(?:day|tag|jour|d[ií]a)\s*\d{1,2}\s*[-–—:.,]\s*", re.I)
"""A day note of a section heading: "(day 3)", "- Day 2", "Day 1: ", "(Tag 2)"."""

_LABWARE_REMARK = lazy_re(r"\s*\(([^()]{1,60})\)\s*:?$")
"""A heading's closing remark in brackets: "(clear flat-bottom 96-well plate)"; when it names
labware it tells the vessel the section works in, not a quantity of the step."""

_SUB_ITEM = lazy_re(r"^\s*(?:\d{1,3}\.\d{1,2}\.?|\(?[a-hA-H][.)]|\(?(?:i{1,3}|iv|v)\)|[-*•·▪])\s")
"""A sub-item or bullet under a heading: "3.1 Flick out ...", "a) Add ...", "- Add ..."."""

_MAX_WORDS = 6

SUMMARY_HEADING = lazy_re(
    r"^\W*(?:description|about(?:\s+this\s+protocol)?|overview|synopsis|summary|"
    r"protocol\s+description|in\s+brief|at\s+a\s+glance|quick\s+(?:guide|reference))"
    r"(?:\W*$|\s*[(:\-–—])", re.I)
"""A heading that announces a summary of the run: "Overview", "Summary (for experienced
users; ...)", "At a glance:": the steps under it are told again in full further on."""


SUMMARY_WORDS = lazy_re(r"\b(?:summary|at\s+a\s+glance|quick\s+(?:guide|reference|protocol)|"
                        r"in\s+brief|brief\s+protocol|short\s+protocol|overview)\b", re.I)
"""A title over the run told again in short lines ("Summary of assay procedure", "At a
glance", "100 µL sample -> 2 h, RT" under it); a step's own name over its details
("Blocking" / "200 µL, 1 h") is no such title."""


_NEXT_ITEM = lazy_re(r"^\s*(?:step\s*)?\d{1,3}[.):]?\s", re.I)
"""The next item of a numbered list ("6. Add ..."): a sibling of the line, not under it."""


_DOTTED = lazy_re(r"^\s*\d{1,3}\.\d{1,2}\.?\s*$")
"""A sub-section number ("5.2"): a plain "4." under it is a step of the section, no sibling."""


_DOTTED_PREFIX = lazy_re(r"^\d{1,3}(?:\.\d{1,3})*\.?$")
_OUTLINE_NUMBER = lazy_re(r"^\s*(\d{1,3}(?:\.\d{1,3})+)\.?\s")
"""An outline number ("5.1.4.1 "): an item whose number extends a line's own number ("5.1")
stands under that line, so the line is the heading of its part, however deep the outline."""


def _is_step_line(line: str | None, numbered: bool, mark: str = "") -> bool:
    """The line below says an action itself: a verb (not an action noun) or a sub-item."""
    if line is None or not line.strip():
        return False
    if _DOTTED_PREFIX.match(mark) and (child := _OUTLINE_NUMBER.match(line)) and \
            child.group(1).startswith(mark.rstrip(".") + "."):
        return True  # "5.1 Preparation (bench)" / "5.1.1 Reaction buffer: ...": its first child
    if numbered and (item := _NEXT_ITEM.match(line)):
        if not _DOTTED.match(mark):
            return False
        line = line[item.end():]  # "5.2 Nitrite Measurement" / "4. Add ...": the step under it
    if _SUB_ITEM.match(line):
        return True
    hit = clause_verb(strip_fronted_instrument(line.strip()))  # ("Using a multichannel, add")
    return hit is not None and hit.form != "nominal" and hit.start < 25


def is_section_heading(line: str, following: str | None, numbered: bool = False,
                       mark: str = "") -> bool:
    """True when ``line`` (a list item's text or a bare line) is a section heading (see module).

    ``following`` is the next line of the source; ``numbered``: ``line`` is a numbered
    list item's text, so that the next numbered item is its sibling - unless ``mark``, the
    item's own number, is a sub-section's ("5.2") and the next one a plain step's ("4.")."""
    text = line.strip().strip("*_#").strip()
    bare = _title_words(text, is_labware)
    if bare is None:
        return False
    day_note = bare != text.rstrip(":").strip()
    if SUMMARY_WORDS.search(bare) and following is not None and is_step_shorthand(following):
        return True  # "9.3 Procedure summary" over "100 µL sample -> 2 h, RT": its short lines
    return day_note or _is_step_line(following, numbered, mark)


def _title_words(text: str, drop_remark: Callable[[str], bool]) -> str | None:
    """The words of ``text`` when they can title a section (short, no quantity, no sentence
    end, noun form), its day note and a closing remark ``drop_remark`` accepts taken off;
    None when they cannot."""
    if not text or len(text) > 70 or text[-1] in ".;!?" or "=" in text:
        return None
    bare = _DAY_NOTE.sub(" ", text).strip().rstrip(":").strip()
    remark = _LABWARE_REMARK.search(bare)
    if remark and drop_remark(remark.group(1)):
        bare = bare[:remark.start()].strip()  # "Plate procedure (96-well plate)": the vessel
    words = bare.split()
    if not words or len(words) > _MAX_WORDS or re.search(r"\d", bare) or not bare[0].isalpha():
        return None
    hit = clause_verb(bare)
    return None if hit is not None and hit.form != "nominal" else bare


def next_text(lines: Sequence[Any], index: int) -> str | None:
    """The next line with text after ``lines[index]`` (lines with a ``text``): a numbered
    sub-section title ("8.1 Summary of the procedure") often stands a blank line above its
    own list."""
    for line in lines[index + 1:index + 3]:
        if line.text.strip():
            return line.text
    return None


_HEADING_NUMBER = lazy_re(r"^\s*(\d{1,3}(?:\.\d{1,3})*)\.?\s")


def outline_number(line: str) -> str:
    """The outline number a line starts with ("11.6.1" of "11.6.1 Principle"), or ""."""
    number = _HEADING_NUMBER.match(line)
    return number.group(1) if number else ""


def is_outline_title(item: str, mark: str, following: str | None,
                     heading_marks: set[str]) -> bool:
    """True when the numbered item ``item`` ("Specimens" of "11.6.2 Specimens") titles a
    sub-section because the outline says so: a sibling ("11.6.1") or the parent ("11.6") of
    its number already numbers a heading (``heading_marks``), its words can title a section
    (a closing remark, "(performed in tubes, on ice)", says how), and the line under it is
    no sibling item ("11.6.3 Add ..." below "11.6.2 Washing" is a terse step list).

    A study plan or an SOP numbers all its sections alike, so its "11.6.2 Specimens" over
    a paragraph is the next section, not a step of the section "11.6.1 Principle" - read as
    a step, every section below stayed under the first one's heading."""
    number = mark.strip().rstrip(".")
    if not _DOTTED_PREFIX.match(number) or "." not in number:
        return False
    parent = number.rsplit(".", 1)[0]
    if not any(m == parent or m.rsplit(".", 1)[0] == parent for m in heading_marks):
        return False
    child = _OUTLINE_NUMBER.match(following or "")
    if child and child.group(1).rsplit(".", 1)[0] == parent:
        return False
    return _title_words(item.strip().strip("*_#").strip(), lambda remark: True) is not None


def states_quantity(line: str) -> bool:
    """True when ``line`` gives a volume, a time or a temperature ("RT 15'", "37C 1H"): a
    step written in capitals, not a section's title."""
    return any(c.isdigit() for c in line) and bool(
        find_durations(line) or find_volumes(line) or find_temperatures(line))


def is_step_shorthand(line: str) -> bool:
    """A verbless note of a plate step ("Sera on: 50 uL per well, 1 h RT", "2nd Ab 1:5000,
    100 ul, 1h"): a volume per well, or a volume and a time - never a title or a heading."""
    if not any(c.isdigit() for c in line):
        return False
    volumes = find_volumes(line)
    return bool(volumes) and (any(v.per == "well" for v in volumes) or bool(find_durations(line)))
