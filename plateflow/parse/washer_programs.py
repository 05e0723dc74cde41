"""A plate washer's program run as a step: "run wash program "W4x300" (4 cycles, 300 µl)".

Run sheets and robot worklists hand the washing to a washer and name its program, with the
cycles and volume in brackets: "RoMa: plate to washer, run wash program "W3x300" (3
cycles, 300 µl/well)", "Start the plate washer program WASH4 (4 x 350 µL)", "Washer:
program "W4x300" (4 x 300 µl)".  Each is a wash of the plate (its repeats and volume from
the brackets, where they are given); a later line that names the same program
("HydroFlex program "W4x300"") runs it again.  Before this, such lines were no step at all
and no warning: a run without its washes.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

RUN_VERBS = frozenset({"run", "start", "execute", "launch", "perform", "use", "select",
                       "program", "load", "call", "apply"})
"""Verbs that set a washer's program going ("program" itself reads as a verb at a line's
start: "Washer: program W4x300 ...")."""

_WASHER_PROGRAM = lazy_re(
    r"\b(?:(?:plate\s+)?wash(?:er|ing)?(?:'s)?\s+(?:program(?:me)?|protocol|routine|method|"
    r"cycle\s+program)|(?:plate\s+)?washer\b)", re.I)
"""The object that names a washer's program: "wash program", "the plate washer protocol",
"washer routine", or the washer itself ("run the plate washer (4 x 300 µL)")."""

_NAME = lazy_re(r"[\"'“‘]([^\"'”’]{1,30})[\"'”’]|"
                r"\bprogram(?:me)?\s+(?:no\.?\s*)?([A-Z0-9][\w-]{0,20})")
"""The program's name: quoted ("W4x300") or the token after "program" (WASH4, 12)."""


_STARTED = lazy_re(r"^\s*(?:start|execute|launch|initiate)\b", re.I)
"""Verbs the verb table does not know ("start the reaction with 5 µL X" is a dispense there):
a clause they open is a washer's run only when it names a washer's program."""


def starts_washer_program(clause: str) -> bool:
    """ "Start the plate washer program WASH4 (4 x 350 µL)", "Execute washer program 12"."""
    return _STARTED.match(clause) is not None and names_washer_program(clause)


def names_washer_program(text: str) -> bool:
    """Whether ``text`` (a verb's object, or a verbless line) names a washer's program."""
    return _WASHER_PROGRAM.search(text) is not None


def program_name(text: str) -> str | None:
    """The program's name, as written (case kept), or None."""
    found = _NAME.search(text)
    if found is None:
        return None
    return (found.group(1) or found.group(2) or "").strip() or None


def wash_text(text: str) -> str:
    """The clause a wash builder reads: "Wash" and the program's own words ("4 cycles,
    300 µl/well" stay; the program's name goes, "W4x300" holds no count or volume)."""
    name = program_name(text)
    if name:
        text = text.replace(name, " ")
    return "Wash " + re.sub(r"\s+", " ", text).strip()
