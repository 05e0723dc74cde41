"""A well capacity the text states is a limit of the run: "25 µL maximum per well" in a
low-volume 384-well plate refuses a plan that fills a well to 38 µL, though the platform's
plate of that size holds more (the text's plate is the one the person will use).

Capacities larger than the run's plate holds are left to the platform's own limit (a
deep-well dilution plate's "2 mL max" says nothing of the assay plate).
"""

from __future__ import annotations

from plateflow.errors import PlatformError
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import Platform
from plateflow.parse.well_totals import stated_capacities
from plateflow.simulate.result import SimulationResult
from plateflow.validate.findings import Finding, Location

CHECK = "plate.stated_capacity"
EPSILON_UL = 1e-6


def _peak(ledger) -> tuple[float, int | None]:  # noqa: ANN001 - a WellLedger
    """The most a well holds at once, and the step that brings it there."""
    now = peak = 0.0
    step = None
    for entry in ledger.entries:
        now += entry.volume_ul if entry.kind == "add" else -entry.volume_ul
        if now > peak:
            peak, step = now, entry.step
    return peak, step


def check_stated_capacity(text: str, layout: PlateLayout, platform: Platform,
                          simulation: SimulationResult | None) -> list[Finding]:
    """An error for the first well the plan fills beyond the smallest capacity the text
    states for the run's wells."""
    if simulation is None or not simulation.wells:
        return []
    try:
        capacity = platform.well_capacity(layout.plate.size)
    except PlatformError:  # a plate size the platform lacks: the compiler said so
        capacity = None
    stated = [s for s in stated_capacities(text) if capacity is None or s[0] <= capacity]
    if not stated:
        return []
    limit, line, words = min(stated)
    for well, ledger in simulation.wells.items():
        peak, step = _peak(ledger)
        if peak > limit + EPSILON_UL:
            at = f" after step [{step + 1}]" if step is not None else ""
            return [Finding(
                criterion="parameter_accuracy", severity="error", check=CHECK,
                location=Location(line=line, wells=[well]),
                message=f"the text says a well holds at most {limit:g} µL ('{words}'), and "
                        f"well {well} holds {peak:g} µL{at}",
                fix="lower the volumes, remove liquid before the addition that overfills, or "
                    "correct the capacity the text states")]
    return []
