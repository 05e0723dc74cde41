"""Amendments that change the printed steps: footnotes marked on a quantity and a section of
changes keyed by step number.  The writer's last word is the value the run uses.

    1. Load 50 ul(a) per well ...            (a) For serum use 20 ul, not 50.
    5. Incubate 30 min(c) at 37 C.            (c) Serum activity is low: extend to 60 min.

    DEVIATIONS FROM THE KIT (apply these)
     - Steps 2, 4 and 6: 4 washes of 250 µL TBS-T instead of 3 x 300.
     - Step 11: read 450 nm with 570 nm reference.

:func:`apply_amendments` rewrites the text before it is read: a marked quantity takes the
one value of its kind its footnote states (a condition before it, "if the sample volume is
20 ul,", and a consequence after it, ", so every well holds 100 ul", are no new value); a
numbered step takes each value its amendment states in place of its own of that kind (the
old value after "not" or "instead of" is no new one), and a value it has no counterpart for
(a reference wavelength, a shaking speed) is added to it.  The footnotes and the section of
changes are then blanked, so they are not read as steps of their own.  The text keeps its
lines, so the line numbers of warnings stay true.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from plateflow.parse.durations import find_durations
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantity_hits import Found
from plateflow.parse.repeats_speeds import find_repeats, find_speeds
from plateflow.parse.temperatures import find_temperatures
from plateflow.parse.volumes import find_volumes
from plateflow.parse.wavelengths import find_wavelengths

_FINDERS: tuple[tuple[str, Callable[[str], list[Found]]], ...] = (
    ("volume", find_volumes), ("duration", find_durations), ("temperature", find_temperatures),
    ("repeats", find_repeats), ("speed", find_speeds), ("wavelength", find_wavelengths))
"""The kinds of value an amendment changes, each with its finder."""
_ADDED = {"speed": ", shaking at {v:g} rpm", "wavelength": ", reference {v:g} nm",
          "temperature": " at {t}", "duration": " for {t}"}
"""How a value the step has no counterpart for is added to it."""

_MARK = lazy_re(r"(?<=[A-Za-zµμ%°])\((?P<m>[a-z])\)")
"""A footnote mark glued to a quantity's unit: "50 ul(a)", "30 min(c)"."""
_FOOTNOTE = lazy_re(r"^\s*\((?P<m>[a-z])\)\s+(?=\S)")
_CHANGES_HEADING = lazy_re(
    r"^\W*(?:[\w ]{0,20}\b)?(?:deviations?|amendments?|modifications?|changes|corrections?|"
    r"errata)\b[^.\n]{0,60}$", re.I)
"""The heading of a section of changes: "DEVIATIONS FROM THE KIT (apply these)", "Our
changes:", "Modifications to the kit protocol"."""
_STEP_ITEM = lazy_re(
    r"^\s*(?:[-*•]\s*)?steps?\s+(?P<nums>\d{1,2}(?:\s*(?:,|&|\+|and|-|–|to)\s*\d{1,2})*)"
    r"\s*[:.)–-]\s*(?=\S)", re.I)
_NUMBERED = lazy_re(r"^\s*(?P<n>\d{1,2})[.)]\s+(?=\S)")
_OLD = lazy_re(r",?\s*\b(?:not|instead\s+of|rather\s+than)\s+[^,;.]*", re.I)
"""The old value an amendment names ("50 µL, not 100 µL", "instead of 3 x 300")."""
_CONDITION = lazy_re(r"^\s*(?:if|when|where|for)\b[^,]*,\s*", re.I)
_CONSEQUENCE = lazy_re(r",\s*(?:so|so\s+that|which|giving|to\s+give)\b.*$", re.I)
_NEGATED = lazy_re(r"\b(?:do\s+not|don't|never|no\s+longer)\b", re.I)
_PARENS = lazy_re(r"\([^()]*\)")


def _numbers(spec: str) -> list[int]:
    """ "2, 4 and 6" -> [2, 4, 6]; "2-4" -> [2, 3, 4]."""
    out: list[int] = []
    for low, high in re.findall(r"(\d+)(?:\s*(?:-|–|to)\s*(\d+))?", spec):
        out.extend(range(int(low), int(high or low) + 1))
    return out


def _body(lines: list[str], first: int, head: int) -> tuple[str, int]:
    """An item's text from ``head`` on line ``first``, with its indented continuation lines;
    and the index of the line after it."""
    parts, end = [lines[first][head:]], first + 1
    while end < len(lines) and lines[end][:1].isspace() and lines[end].strip() and not (
            _STEP_ITEM.match(lines[end]) or _FOOTNOTE.match(lines[end])
            or _NUMBERED.match(lines[end])):
        parts.append(lines[end].strip())
        end += 1
    return " ".join(p.strip() for p in parts), end


def _new_values(text: str) -> dict[str, list[Found]]:
    """The values an amendment states, by kind: remarks, denied instructions and old values
    left out."""
    text = _PARENS.sub(" ", text)
    kept = [s for s in re.split(r"(?<=[.;])\s+", text) if not _NEGATED.search(s)]
    text = _CONSEQUENCE.sub("", _CONDITION.sub("", _OLD.sub("", " ".join(kept))))
    return {kind: [f for f in find(text) if not f.hedge and not f.alternatives]
            for kind, find in _FINDERS}


def _masked(text: str) -> str:
    """``text`` with what is in brackets blanked (same length): a concentration's remark."""
    return _PARENS.sub(lambda m: " " * len(m.group(0)), text)


def _replacement(old: Found, new: Found) -> str:
    if old.kind in {"repeats", "wavelength", "speed"}:
        return re.sub(r"\d+(?:[.,]\d+)?", f"{float(new.value):g}", old.text, count=1)
    return new.text.rstrip(".")


def _amend_step(step: str, values: dict[str, list[Found]]) -> str:
    """``step`` with each value of ``values`` in place of its own of that kind (or added)."""
    edits: list[tuple[int, int, str]] = []
    added = ""
    masked = _masked(step)
    for kind, find in _FINDERS:
        own = find(masked)
        for new in values[kind]:
            same_role = [f for f in own if f.role == new.role]
            if same_role:
                old = same_role[0]
                own.remove(old)
                if old.value != new.value:
                    edits.append((old.start, old.end, _replacement(old, new)))
            elif kind in _ADDED and isinstance(new.value, int | float):
                added += _ADDED[kind].format(v=float(new.value), t=new.text)
    for start, end, text in sorted(edits, reverse=True):
        step = step[:start] + text + step[end:]
    if added:
        body = step.rstrip()
        stop = "." if body.endswith(".") else ""
        step = body[:len(body) - len(stop)] + added + stop + step[len(body):]
    return step


def _footnotes(lines: list[str]) -> dict[str, tuple[int, int, str]]:
    """Each footnote ``mark -> (first line, line after it, text)``, from the last block of
    them (footnotes stand below what they mark)."""
    notes: dict[str, tuple[int, int, str]] = {}
    index = 0
    while index < len(lines):
        match = _FOOTNOTE.match(lines[index])
        if match is None:
            index += 1
            continue
        text, end = _body(lines, index, match.end())
        notes[match.group("m")] = (index, end, text)
        index = end
    return notes


def _apply_footnotes(lines: list[str]) -> None:
    notes = _footnotes(lines)
    if not notes:
        return
    used: set[str] = set()
    for number, line in enumerate(lines):
        if "(" not in line or _FOOTNOTE.match(line):
            continue
        for mark in reversed(list(_MARK.finditer(line))):
            note = notes.get(mark.group("m"))
            if note is None or note[0] <= number:
                continue  # a footnote stands below the line it marks
            before = line[:mark.start()]
            kind, old = next(((kind, hits[-1]) for kind, find in _FINDERS
                              if (hits := find(before)) and hits[-1].end == len(before)),
                             ("", None))
            new = _new_values(note[2]).get(kind, []) if old else []
            values = {f.value for f in new}
            if old is None or len(values) != 1 or new[0].alternatives:
                continue  # no value of the marked kind, or more than one: left as written
            line = line[:old.start] + new[0].text.rstrip(".") + line[mark.end():]
            used.add(mark.group("m"))
        lines[number] = line
    for mark in used:
        first, end, _ = notes[mark]
        for index in range(first, end):
            lines[index] = ""


def _numbered_steps(lines: list[str], before: int) -> dict[int, tuple[int, int]]:
    """The numbered steps above line ``before``: ``number -> (first line, line after)``."""
    steps: dict[int, tuple[int, int]] = {}
    for index in range(before):
        match = _NUMBERED.match(lines[index])
        if match:
            _, end = _body(lines, index, match.end())
            steps[int(match.group("n"))] = (index, min(end, before))
    return steps


def _apply_step_changes(lines: list[str]) -> None:
    for head, line in enumerate(lines):
        if not _CHANGES_HEADING.match(line) or len(line.strip()) > 80:
            continue
        items: list[tuple[list[int], str]] = []
        index, end = head + 1, head + 1
        while index < len(lines) and (match := _STEP_ITEM.match(lines[index])):
            text, index = _body(lines, index, match.end())
            items.append((_numbers(match.group("nums")), text))
            end = index
        steps = _numbered_steps(lines, head)
        if not items or not all(n in steps for numbers, _ in items for n in numbers):
            continue  # not a list of changes to this text's numbered steps
        for numbers, text in items:
            values = _new_values(text)
            for n in numbers:
                first, after = steps[n]
                joined = "\n".join(lines[first:after])
                amended = _amend_step(joined, values).split("\n")
                if len(amended) == after - first:
                    lines[first:after] = amended
        for blank in range(head, end):
            lines[blank] = ""
        return


def apply_amendments(text: str) -> str:
    """``text`` with its footnotes' and its section of changes' values in the steps they
    change, and those footnotes and that section blanked."""
    if "(" not in text and not re.search(r"(?i)\bsteps?\s+\d", text):
        return text  # (most texts)
    lines = text.split("\n")
    _apply_footnotes(lines)
    _apply_step_changes(lines)
    return "\n".join(lines)


__all__ = ["apply_amendments"]
