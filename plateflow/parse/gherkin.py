"""A Gherkin feature file ("Feature:" / "Background:" / "Scenario:" over "Given/When/Then/
And/But" lines), written as the protocol it describes.

A lab that tests its methods like software keeps a protocol as a feature file::

    Feature: PK activity
      Background:
        Given assay buffer is 50 mM Tris pH 7.5
      Scenario: Start the reaction
        When I add 20 uL of lysate per well
        And the reader shakes the plate for 5 s
        Then the A340 should fall by 0.02-0.05 per min

Read as prose, "When I add" was no instruction and the Background's lines and the
expected results ran into the steps.  :func:`gherkin_as_text` writes the feature's name as
the title (its description lines blank), the Background under a preparation heading (its
lines are bench work), each scenario under its own heading, each action ("When", or "Then"
with a doer) as an instruction without its keyword and doer, the verb in its base form ("the
reader shakes" -> "Shake"), each step ending with its full stop; it blanks an expected result
("Then" with no doer: "the A340 should ..."), with its continuation lines and table, and the
comment ("#") and tag ("@") lines.  A Scenario Outline's steps are written once for each row
of its Examples table, "<volume>" filled in, all on its first step's line.  A precondition of
a scenario ("Given") keeps its words; a data table ("| ... |") is left to the table readers.
Line breaks are kept, so every line number of the text stays valid.  The keywords, doers and
headings are in ``lexicon/gherkin.yaml``; a text with no "Feature:" over a scenario, and no
"Scenario:" line and "When" step, is unchanged.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_COMMENT = lazy_re(r"^[ \t]*[#@]")  # a comment, or a tag line ("@smoke @plate")
_TABLE = lazy_re(r"^[ \t]*\|")
_END = lazy_re(r"[.!?:;]\s*$")
_PLACEHOLDER = lazy_re(r"<([^<>\n]{1,40})>")  # an outline's "<volume>"


def _words(words: list[str]) -> str:
    return "|".join(re.escape(w).replace(r"\ ", r"\s+") for w in sorted(words, key=len,
                                                                          reverse=True))


@dataclass(frozen=True)
class _Patterns:
    part: re.Pattern[str]  # "  Scenario: name"
    step: re.Pattern[str]  # "    When I add ..."
    gate: re.Pattern[str]
    actor: re.Pattern[str]  # "I dispense", "the reader then shakes"
    kinds: dict[str, str]  # lower-case keyword -> feature/background/scenario/given/when/...
    background_heading: str


@cache
def _patterns() -> _Patterns:
    data = lexicon("gherkin.yaml")
    parts = data["feature"] + data["background"] + data["scenario"] + data["outline"] + \
        data["examples"]
    steps = data["given"] + data["when"] + data["then"] + data["more"] + data["any"]
    kinds = {word.lower(): kind for kind in ("feature", "background", "scenario", "outline",
                                             "examples", "given", "when", "then", "more", "any")
             for word in data[kind]}
    return _Patterns(
        part=re.compile(rf"^(?P<lead>[ \t]*)(?P<key>{_words(parts)})[ \t]*:[ \t]*(?P<rest>.*)$"),
        step=re.compile(rf"^(?P<lead>[ \t]*)(?P<key>{_words(steps)})[ \t]+(?P<rest>\S.*)$"),
        gate=re.compile(rf"(?m)^[ \t]*(?:{_words(data['gate'])})[ \t]*:"),
        actor=re.compile(rf"(?i)^(?:{_words(data['actors'])})\s+(?:(?:{_words(data['adverbs'])})"
                         r"\s+)*(?P<verb>[a-z][a-z-]*)\b"),
        kinds=kinds, background_heading=data["background_heading"])


def _instruction(words: str) -> str | None:
    """A doer's step as an instruction ("I dispense 180 uL" -> "Dispense 180 uL"), or None
    when it opens with no doer and verb of ours."""
    from plateflow.parse.verbs import lemma  # (imported here: see gherkin_as_text)

    actor = _patterns().actor.match(words)
    verb = lemma(actor.group("verb")) if actor else None
    if actor is None or verb is None:
        return None
    return verb.capitalize() + words[actor.end("verb"):]


def _blank(line: str) -> str:
    return " " * len(line)


def _is_gherkin(text: str) -> bool:
    """A "Feature:" line over a part of scenarios ("Example:", "Scenario:"), or a
    "Scenario:" line and a "When" step (a file pasted without its Feature line)."""
    pats = _patterns()
    kinds = {pats.kinds[m.group("key").lower()] for line in text.splitlines()
             if (m := pats.part.match(line) or pats.step.match(line))}
    return bool(kinds & {"scenario", "outline"}) and "feature" in kinds or (
        "when" in kinds and pats.gate.search(text) is not None)


@dataclass
class _Outline:
    """A Scenario Outline: its steps (the lines of each) and its Examples lines."""

    steps: list[list[int]] = field(default_factory=list)
    # each "Examples:" line with its table's rows (an outline may have more than one)
    examples: list[list[int]] = field(default_factory=list)


def _cells(row: str) -> list[str]:
    return [cell.strip() for cell in row.strip().strip("|").split("|")]


def _expand(out: list[str], outline: _Outline) -> None:
    """An outline's steps once for each row of its Examples, "<name>" as the row says, all
    on its first step's line (the others blank): the lines stay as many as they were."""
    tables = [[_cells(out[i]) for i in block if _TABLE.match(out[i])]
              for block in outline.examples]
    runs = [dict(zip(rows[0], row, strict=False))  # (a short row leaves its "<name>")
            for rows in tables for row in rows[1:]]
    if not runs or not outline.steps:
        return  # no table of values: the steps stay as written, "<volume>" and all
    steps = [" ".join(out[i].strip() for i in lines) for lines in outline.steps]

    def filled(step: str, values: dict[str, str]) -> str:
        return _PLACEHOLDER.sub(lambda m: values.get(m.group(1).strip(), m.group(0)), step)

    written = " ".join(filled(step, values) for values in runs for step in steps)
    first = outline.steps[0][0]
    lead = out[first][:len(out[first]) - len(out[first].lstrip())]
    for index in [i for lines in outline.steps + outline.examples for i in lines]:
        out[index] = _blank(out[index])
    out[first] = lead + written


def gherkin_as_text(text: str) -> str:
    """``text`` with a feature file's steps written as instructions (module doc); ``text``
    itself when it is no feature file."""
    if ":" not in text or not _is_gherkin(text):
        return text
    pats = _patterns()
    lines = text.split("\n")
    out = list(lines)
    part = ""  # feature, background, scenario, outline or examples: the part the line is in
    kind = "given"  # what an "And" line goes on with
    step_line: int | None = None  # the last line of the step being written (its full stop)
    blanking = False  # the lines under an expected result go with it
    outlines: list[_Outline] = []

    def end_step() -> None:
        nonlocal step_line
        if step_line is not None and not _END.search(out[step_line]):
            out[step_line] = out[step_line].rstrip() + "."
        step_line = None

    for index, line in enumerate(lines):
        if not line.strip():
            end_step()
            continue
        if _COMMENT.match(line):
            out[index] = _blank(line)
            continue
        head = pats.part.match(line)
        if head:
            end_step()
            blanking = False
            said = pats.kinds[head.group("key").lower()]
            if said == "examples" and part in {"outline", "examples"}:
                part = said
                outlines[-1].examples.append([index])
                continue
            part = "scenario" if said == "examples" else said  # (one of no outline: a part)
            kind = "given"  # (an "And" first in a part goes on with no step above it)
            lead, rest = head.group("lead"), head.group("rest").strip()
            if part == "outline":
                outlines.append(_Outline())
            if part == "feature":
                out[index] = lead + rest  # the feature's name: the text's title
            elif part == "background":
                out[index] = f"## {pats.background_heading}"
            else:  # "## Scenario: Results": its own heading ends the one above
                out[index] = f"## {line.strip()}"
            continue
        if part == "examples":
            outlines[-1].examples[-1].append(index)  # the table of the outline's values
            continue
        step = pats.step.match(line)
        if step and part in {"background", "scenario", "outline"}:
            end_step()
            said = pats.kinds[step.group("key").lower()]
            kind = kind if said == "more" else said
            lead, rest = step.group("lead"), step.group("rest")
            # ("*" names no kind: a doer's step is an action, other words are kept)
            written = _instruction(rest) if part != "background" and (
                kind in {"when", "then"} or said == "any") else None
            if said == "any" and written is None:
                kind = "given"
            blanking = part != "background" and kind == "then" and written is None
            if blanking:
                out[index] = _blank(line)  # "Then the A340 should be ...": a result, no step
                continue
            out[index] = lead + (written or rest)
            step_line = index
            if part == "outline":
                outlines[-1].steps.append([index])
            continue
        if blanking or step_line is None and not _TABLE.match(line):
            out[index] = _blank(line)  # a description line, or a result's own lines
        elif not _TABLE.match(line):
            step_line = index  # a step that runs on to this line
            if part == "outline":
                outlines[-1].steps[-1].append(index)
    end_step()
    for outline in outlines:
        _expand(out, outline)
    return "\n".join(out)
