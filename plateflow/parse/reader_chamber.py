"""A wait in the reader takes the temperature its chamber is set to.

Kinetic run sheets set the reader up once, apart from the steps ("reader, set up before the
plate goes in: chamber 37 °C, let it settle"), and then say only "into reader, equilibrate
10 min" and "shake 1 min -> rest 1 min -> read".  Those waits happen in the chamber, at its
temperature.  A temperature is the chamber's when its line names the reader or its chamber,
or when it is an indented line under a heading that does, and no step was read from that
line; with one such temperature, each wait from the step that puts the plate into the reader
(or the first read) to the last read that states none takes it, with a warning.  Room
temperature is no setting: the reader stands in the room.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import IncubateStep, ReadStep
from plateflow.model.quantities import Range
from plateflow.parse.context import Draft
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_temperatures

_READER = lazy_re(r"\b(?:readers?|chamber)\b", re.I)
_INTO_READER = lazy_re(r"\b(?:in|into|inside|on|to)\s+(?:the\s+)?(?:[\w-]+\s+)?readers?\b", re.I)


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip(" \t"))


def _chamber_temperatures(lines: list[str], step_lines: set[int]) -> set[float]:
    """The set temperatures of the reader's chamber the text states apart from its steps."""
    found: set[float] = set()
    for number, line in enumerate(lines, 1):
        if number in step_lines or not line.strip():
            continue
        temps = [t.value for t in find_temperatures(line) if not isinstance(t.value, Range)]
        if not temps:
            continue
        named = bool(_READER.search(line))
        if not named and _indent(line):
            heading = next((lines[i] for i in range(number - 2, -1, -1)
                            if lines[i].strip() and _indent(lines[i]) < _indent(line)), "")
            named = bool(_READER.search(heading))
        if named:
            found.update(float(t) for t in temps)
    return found


def reader_chamber_waits(drafts: list[Draft], text: str) -> None:
    """Give the waits in the reader the chamber temperature the text sets (module doc)."""
    if "eader" not in text and "hamber" not in text:
        return
    reads = [i for i, d in enumerate(drafts) if isinstance(d.step, ReadStep)]
    if not reads:
        return
    lines = text.split("\n")
    temps = _chamber_temperatures(lines, {d.span.line for d in drafts})
    if len(temps) != 1:
        return
    temperature = temps.pop()
    start = next((i for i, d in enumerate(drafts) if _INTO_READER.search(d.clause)
                  or _INTO_READER.search(d.span.text or "")), reads[0])
    for draft in drafts[start:reads[-1]]:
        step = draft.step
        if isinstance(step, IncubateStep) and step.temperature_c is None:
            step.temperature_c = temperature
            step.warnings.append(f"no temperature in this step: the wait is in the reader, "
                                 f"whose chamber the text sets to {temperature:g} °C")
