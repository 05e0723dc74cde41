"""A glossary of the text's own abbreviations: its terms are written out where the steps
use them, and its lines are no steps.

A notebook that abbreviates everything defines its shorthand once, often only at the end:

    3. WB x3, 200 uL.          Glossary
    4. BB 150 uL/well, 1 h RT. WB xN   wash N times with wash buffer (PBS-T)
    8. SS 50 uL.               BB      blocking buffer, 1x
                               o/n     overnight, here 16-18 h

Read as written, "WB x3" was a liquid of 200 uL and "o/n overnight, here 16-18 h" a wait
after the stop.  :func:`apply_glossary` finds a glossary under a heading of
``lexicon/glossaries.yaml``, blanks its lines (line breaks kept) and writes each term out in
the rest of the text: a term with a count ("WB xN") as its definition with that count ("wash
3 times with wash buffer"), a term whose definition states a time as that time ("o/n" ->
"16-18 h"), any other as its definition's name (the words before its first comma, "=" or
bracket: "blocking buffer").
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_durations, find_volumes

_ENTRY = lazy_re(r"^[ \t]*(?P<term>[A-Za-z][\w/+.-]{0,11}(?:[ \t]+[xX×]?[Nn#])?)"
                    r"(?:[ \t]{2,}|\t|[ \t]*(?:=|:|[-–—])[ \t]+)(?P<definition>\S.*)$")
_COUNTED = lazy_re(r"^(?P<stem>.+?)[ \t]+(?P<x>[xX×]?)[Nn#]$")
_NAME_END = lazy_re(r"\s*(?:[,;=(]|\.\s|\.$|\s[-–—]\s)")
_MIN_ENTRIES = 3


@cache
def _headings() -> re.Pattern[str]:
    words = "|".join(re.escape(str(w)) for w in lexicon("glossaries.yaml")["headings"])
    return re_compile(rf"^[ \t#*_]*(?:{words})[ \t]*:?[ \t*_]*$", re.I)


def _column(lines: list[str]) -> int | None:
    """The column the definitions start at, where most entries line them up."""
    starts = [m.start("definition") for line in lines if (m := _ENTRY.match(line))]
    best = max(set(starts), key=starts.count) if starts else None
    return best if best is not None and starts.count(best) >= _MIN_ENTRIES else None


def _entry(line: str, column: int | None) -> tuple[str, str] | None:
    match = _ENTRY.match(line)
    if match and not line[:1].isspace():
        return match.group("term"), match.group("definition").strip()
    if column and len(line) > column and line[column - 1] == " " and not line[:1].isspace() \
            and len(line[:column].split()) == 1:  # "HRP-SNA horseradish ...": one space short
        return line[:column].strip(), line[column:].strip()
    return None


def _entries(lines: list[str], start: int) -> tuple[dict[str, str], int]:
    """The glossary's entries below its heading on line ``start`` (0-based), and the line after
    its last entry (an entry's wrapped lines, indented, go with it)."""
    body = lines[start + 1:start + 80]
    column = _column(body)
    entries: dict[str, str] = {}
    end, last = start + 1, ""
    for number in range(start + 1, min(len(lines), start + 80)):
        line = lines[number]
        if not line.strip():
            if entries:
                break
            continue
        entry = _entry(line, column)
        if entry:
            last = entry[0]
            entries[last] = entry[1]
        elif last and line[:1].isspace():
            entries[last] += " " + line.strip()  # the entry's wrapped line
        else:
            break
        end = number + 1
    return entries, end


def _replacement(term: str, definition: str) -> tuple[re.Pattern[str], object] | None:
    counted = _COUNTED.match(term)
    if counted:  # "WB xN": "WB x3" is the definition with 3 for its N
        stem, x = re.escape(counted.group("stem")), "[xX×]" if counted.group("x") else ""
        said = _NAME_END.split(definition, maxsplit=1)[0] if "(" in definition else definition
        return (re.compile(rf"(?<![\w/]){stem}[ \t]*{x}[ \t]*(?P<n>\d{{1,2}})\b"),
                lambda m, said=said: re.sub(r"\b[Nn]\b|#", m.group("n"), said, count=1))
    if len(term) < 2 or term.islower() and "/" not in term:
        return None  # a plain word ("wash", "plate") is no abbreviation to write out
    # ("overnight, here 16-18 h": the hours the text means by its "o/n")
    durations = sorted(find_durations(definition), key=lambda d: not re.search(r"\d", d.text))
    said = durations[0].text if durations else \
        re.sub(r"^(?:the|a|an)\s+", "", _NAME_END.split(definition, maxsplit=1)[0], flags=re.I)
    if not said.strip():
        return None
    return re.compile(rf"(?<![\w/-]){re.escape(term)}(?![\w/-])"), lambda _m, said=said: said


def apply_glossary(text: str) -> str:
    """``text`` with its glossary's terms written out and the glossary blanked (module doc)."""
    lower = text.lower()
    if not any(w in lower for w in ("gloss", "abbrev", "acronym", "definition", "legend",
                                    "abkürz", "abrév", "abrev", "glosar")):
        return text
    lines = text.split("\n")
    heading = _headings()
    for start, line in enumerate(lines):
        if not heading.match(line):
            continue
        entries, end = _entries(lines, start)
        if len(entries) < _MIN_ENTRIES:
            continue
        rules = [r for r in (_replacement(t, d) for t, d in entries.items()) if r is not None]
        for number in range(start, end):
            lines[number] = " " * len(lines[number])
        for number, body in enumerate(lines):
            if start <= number < end or not body.strip():
                continue
            for pattern, write in rules:
                body = pattern.sub(write, body)  # type: ignore[arg-type]
            lines[number] = body
        return "\n".join(lines)
    return text


_CODE_DEFINITION = lazy_re(
    r"^[ \t]*(?:[-*•][ \t]+)?(?P<q>[`\"'“]?)(?P<name>[A-Za-z][\w.-]*(?:\d|_)[\w.-]*)"
    r"(?P=q)[ \t]*(?:=|:|[-–—])[ \t]+(?P<definition>\S*\d.*)$", re.M)
"""A named program or recipe defined on a line of its own: "`W384_3X80` = 3 cycles, 80 uL/well
PBS-T", "WASH-4: 4 x 300 µL": a name with a digit or an underscore, a definition that counts."""


_NO_PROGRAM = lazy_re(r"->|→|\binto\b|\bto\s+(?:all\s+|each\s+|the\s+)?(?:wells?|columns?|rows?)\b|"
                      r"^step\b", re.I)
"""A line that names a step and says what goes where ("`step_4` : 25 uL beads -> all
wells") is that step, not the definition of a program."""


def apply_named_definitions(text: str) -> str:
    """``text`` with each use of a program defined on a line of its own followed by its
    definition in brackets ("run `W384_3X80`" -> "run `W384_3X80` (3 cycles, 80 uL/well
    PBS-T)"), and the defining lines blanked: they are materials, not steps."""
    if "=" not in text and ":" not in text:
        return text
    found = {m.group("name"): (m.start(), m.end(), m.group("definition").strip().rstrip("."))
             for m in _CODE_DEFINITION.finditer(text)
             if not _NO_PROGRAM.search(m.group("definition")) and not _NO_PROGRAM.search(
                 m.group("name")) and find_volumes(m.group("definition"))}
    if not found:
        return text
    lines = set()
    for name, (start, end, _definition) in found.items():
        uses = [m for m in re.finditer(rf"[`\"'“]?(?<![\w.-]){re.escape(name)}(?![\w-])[`\"'”]?",
                                       text) if not start <= m.start() < end]
        if uses:
            lines.add((start, end))
    if not lines:
        return text
    kept = {n: f for n, f in found.items() if (f[0], f[1]) in lines}
    out, at = [], 0
    for start, end in sorted(lines):
        out.append(text[at:start])
        out.append(re.sub(r"[^\n]", " ", text[start:end]))
        at = end
    out.append(text[at:])
    text = "".join(out)
    for name, (_start, _end, definition) in kept.items():
        text = re.sub(rf"(?P<use>[`\"'“]?(?<![\w.-]){re.escape(name)}(?![\w-])[`\"'”]?)",
                      lambda m, d=definition: f"{m.group('use')} ({d})", text)
    return text


__all__ = ["apply_glossary", "apply_named_definitions"]
