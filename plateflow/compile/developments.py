"""Timed developments: a substrate added, then the stop or read that ends its colour.

Between a substrate's dispense and the stop (or the read, for an unstopped substrate) the
signal grows with every second: nothing there may wait for a person.  The compiler loads
cared-for reagents outside these windows and develops in the dark uncovered rather than
ask for a lid by hand (``care``); the export places its resource stops outside them
(``plateflow.export.resources``); the validator names any pause left inside
(``plateflow.validate.time_limits``).  One definition serves all three.
"""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, StructuredProtocol

_WAITS = ("incubate", "shake")


def developments(protocol: StructuredProtocol) -> list[tuple[int, int]]:
    """(substrate dispense, the stop or read that ends it) of each timed development."""
    from plateflow.assays import reagent_role  # the role tables load only where asked

    steps = protocol.instrument
    out = []
    for i, step in enumerate(steps):
        if not isinstance(step, DispenseStep) or reagent_role(step.reagent or "") != "substrate":
            continue
        end = next((j for j in range(i + 1, len(steps)) if steps[j].op not in _WAITS), None)
        if end is not None and (steps[end].op == "read" or (
                isinstance(steps[end], DispenseStep)
                and reagent_role(steps[end].reagent or "") == "stop")):
            out.append((i, end))
    return out
