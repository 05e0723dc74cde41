"""The run's plate step by step: what each well holds after each instrument step.

The review's step timeline (a slider under the run's plate) draws, for a chosen step,
the volume each well holds once that step is done, from the simulator's ledger (the same
movements the well inspector lists).  Point 0 is the plate before the run (what the
layout or a person puts there); point ``k`` is after instrument step ``k``.
"""

from __future__ import annotations

from typing import Any


def plate_timeline(record: Any) -> dict:
    """``points`` (label per point) and ``wells``: well -> µL held after each point.

    A movement without a step (a command outside any step) counts at the point of the
    movement before it in the same well, so the volumes always follow the ledger.
    """
    final = record.final
    protocol = final.protocol if final else None
    simulation = final.simulation if final else None
    steps = list(protocol.instrument) if protocol is not None else []
    points = [{"point": 0, "step": None, "label": "before the run"}]
    points += [{"point": i + 1, "step": i + 1, "label": f"after #{i + 1} {s.op}"}
               for i, s in enumerate(steps)]
    wells: dict[str, list[float]] = {}
    if simulation is None:
        return {"simulated": False, "points": points, "wells": wells}
    for name, ledger in simulation.wells.items():
        change = [0.0] * len(points)
        point = 0
        for entry in ledger.entries:
            if entry.step is not None:
                point = min(entry.step + 1, len(points) - 1)
            elif entry.index < 0:
                point = 0
            sign = 1.0 if entry.kind == "add" else -1.0
            change[point] += sign * entry.volume_ul
        held, total = [], 0.0
        for delta in change:
            total = max(0.0, total + delta)  # rounding never shows a negative volume
            held.append(round(total, 3))
        if any(held):
            wells[name] = held
    return {"simulated": True, "points": points, "wells": wells}
