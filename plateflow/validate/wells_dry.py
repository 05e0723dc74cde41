"""A text that says the wells must not dry is held to it (check ``plate.wells_dry``).

"Do not let the wells dry out between washes", "never allow the cells to dry", "don't
leave cells dry > 1 min": the simulator times how long a well that held liquid stands
empty before its next addition (``SimulationResult.longest_empty_s``: during a wash and
between the last wash and the next reagent).  A stated limit ("> 1 min") that the plan
exceeds is an error; "do not let them dry" with no number is a warning past
:data:`DEFAULT_LIMIT_S`, for the person to review (a robot that gives the samples one well
at a time leaves the last washed well empty for minutes).
"""

from __future__ import annotations

import re

from plateflow.model.quantities import resolve
from plateflow.parse.quantities import find_durations
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.simulate.result import SimulationResult
from plateflow.validate.findings import Finding, Location

CHECK = "plate.wells_dry"
DEFAULT_LIMIT_S = 300.0
"""Five minutes: past this a washed, coated well begins to dry at room temperature."""

_NOT_DRY = re_compile(
    r"\b(?:do\s+not|don'?t|never|must\s+not|should\s+not|avoid|without)\s+"
    r"(?:(?:let(?:ting)?|allow(?:ing)?|leav(?:e|ing)|having)\s+)?(?:the\s+)?"
    r"(?:(?:wells?|plates?|cells?|monolayers?|membranes?)\s+)?(?:to\s+)?(?:be\s+)?"
    r"(?:dry|drying|become\s+dry|get\s+dry|stand\s+dry|go\s+dry|dry\s+out)\b[^.;\n]*", re.I)
"""The instruction and the rest of its clause (where a stated limit stands)."""


def _minutes(seconds: float) -> str:
    return f"{seconds / 60:.1f} min" if seconds >= 60 else f"{seconds:.0f} s"


def check_wells_dry(text: str, simulation: SimulationResult | None) -> list[Finding]:
    """The finding of the module doc for the first such instruction, or none."""
    if simulation is None or not simulation.ok or simulation.longest_empty_s <= 0:
        return []
    said = _NOT_DRY.search(text)
    if said is None:
        return []
    stated = [resolve(d.value) for d in find_durations(said.group(0))]
    stated = [s for s in stated if isinstance(s, int | float) and s > 0]
    limit = float(stated[0]) if stated else DEFAULT_LIMIT_S
    empty = simulation.longest_empty_s
    if empty <= limit:
        return []
    line = text.count("\n", 0, said.start()) + 1
    until = (f" until step [{simulation.longest_empty_step + 1}]"
             if simulation.longest_empty_step is not None else "")
    words = " ".join(said.group(0).split())[:80]
    return [Finding(
        criterion="parameter_accuracy", severity="error" if stated else "warning",
        check=CHECK,
        location=Location(line=line, wells=[simulation.longest_empty_well]
                          if simulation.longest_empty_well else []),
        message=f"the text says '{words}', and well {simulation.longest_empty_well} stands "
                f"empty {_minutes(empty)}{until}"
                + ("" if stated else f" (over {_minutes(limit)}, when a washed well begins "
                   "to dry)"),
        fix="give the standards and samples by hand (--samples manual) or with a wider head, "
            "so that the wells are filled sooner after the wash; or acknowledge the time")]
