"""The fix a compile refusal gives the user: what to write, not "as the reason says".

A refusal that names a module's range ("150 rpm is outside the shaker's 200 to 3000 rpm",
"4 °C is outside the heating plate's 20 to 95 °C") says which values the robot can do; the
fix says to state one of them for that step, or to do the step by hand.
"""

from __future__ import annotations

import re

_RANGE = re.compile(r"(?P<value>-?[\d.]+) (?P<unit>rpm|°C|nm|µL) is outside the "
                    r"(?P<what>[\w' -]{1,40}?)(?: range)? (?P<low>-?[\d.]+) to "
                    r"(?P<high>-?[\d.]+)")


def compile_fix(reason: str, step: int | None) -> str:
    """The fix for a compile refusal ``reason`` at 0-based ``step`` (None: no step named)."""
    where = f"step [{step + 1}]" if step is not None else "the protocol"
    found = _RANGE.search(reason)
    if found is None:
        return f"correct {where} as the reason says"
    unit, what = found.group("unit"), found.group("what").replace("'s", "")
    return (f"give {where} a value from {found.group('low')} to {found.group('high')} {unit} "
            f"(the range of the {what}) instead of {found.group('value')} {unit}, "
            "or do that step by hand")
