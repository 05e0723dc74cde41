"""How long each well's substrate develops on the plan's clock (check
``plan.development_time``).

A kit's "add 100 µL TMB, incubate 10 min, add 50 µL stop" times each well from its own
substrate to its own stop.  A robot that needs ten minutes to fill a 384-well plate with a
few channels, and then waits the ten minutes the text states, stops the first well after
twenty: every well develops the wait plus the filling time, since the stop follows in the
same order at the same pace.  The top standards saturate and the curve is not the kit's.
The per-well time is read from the plan: for each well, its stop's dispense less its
substrate's dispense.  An unstopped substrate read at once has a spread of starts, no longer
development of every well (``plan.reaction_start`` weighs it before a kinetic read).

Longer than the stated wait by more than ``development_over`` of ``limits.yaml`` (and at
least ``development_over_min_s``) is a warning; by more than ``development_error`` an error:
the run is not the assay the text describes.  The fix names the trips that make the spread
and the wait that would give each well its time.
"""

from __future__ import annotations

from plateflow.compile.developments import developments
from plateflow.model.commands import CommandSequence
from plateflow.model.locations import PlateWells
from plateflow.model.platform import Platform
from plateflow.model.protocol import DispenseStep, StructuredProtocol
from plateflow.model.quantities import resolve
from plateflow.simulate.clock import command_times
from plateflow.validate.findings import Finding, Location
from plateflow.validate.limits import limits_table

CHECK = "plan.development_time"


def _well_times(sequence: CommandSequence, times: list[tuple[float, float]],
                step: int) -> dict[str, float]:
    """Each well's first dispense time (s) in ``step``."""
    found: dict[str, float] = {}
    for k, command in enumerate(sequence.commands):
        if command.step == step and command.op == "DISPENSE" and \
                isinstance(command.dest, PlateWells):
            for well in command.dest.wells:
                found.setdefault(well, times[k][0])
    return found


def _minutes(seconds: float) -> str:
    return f"{seconds / 60:.1f} min"


def check_development_times(protocol: StructuredProtocol | None, sequence: CommandSequence,
                            platform: Platform) -> list[Finding]:
    """One finding per timed development whose wells develop longer than the text says."""
    if protocol is None:
        return []
    table = limits_table()
    steps = protocol.instrument
    times: list[tuple[float, float]] | None = None
    findings: list[Finding] = []
    for i, end in developments(protocol):
        if getattr(steps[i], "from_layout", False) or not isinstance(steps[end], DispenseStep):
            # each well's own reacted mixture moved in: its colour is made already; an
            # unstopped substrate read at once is a spread of starts (plan.reaction_start
            # weighs it before a kinetic read), not a longer development of every well
            continue
        waits = [resolve(getattr(s, "duration_s", None)) for s in steps[i + 1:end]]
        if not waits or any(w is None for w in waits):
            continue  # an untimed wait ("until blue"): the text's own measure, not ours
        stated = float(sum(waits))  # type: ignore[arg-type]
        times = times or command_times(sequence, platform)
        substrate = _well_times(sequence, times, i)
        if not substrate:
            continue  # added by hand at a pause: the person's time
        stops = _well_times(sequence, times, end)
        spans = [stops[w] - t for w, t in substrate.items() if w in stops]
        if not spans:
            continue
        longest = max(spans)
        over = longest - stated
        if over < table["development_over_min_s"] or longest <= stated * (
                1 + table["development_over"]):
            continue
        error = longest > stated * (1 + table["development_error"])
        step = steps[i]
        assert isinstance(step, DispenseStep)
        findings.append(Finding(
            criterion="execution_order", severity="error" if error else "warning",
            check=CHECK, location=Location(step=i),
            message=f"step [{i + 1}] ({step.reagent}) develops for {_minutes(stated)} in the "
                    f"text, but on the plan's clock a well develops up to {_minutes(longest)} "
                    f"(the {len(substrate)} wells take {_minutes(over)} to fill, and the "
                    "stop follows in the same order)",
            fix=(f"fill the plate in fewer trips (a wider head), shorten the wait to "
                 f"{_minutes(stated - over)} so that each well develops {_minutes(stated)}, "
                 "or add the substrate by hand at a pause") if over < stated else
                "the plate takes longer to fill than the whole development: fill it in fewer "
                "trips (a wider head) or add the substrate by hand at a pause and start the "
                "stop as soon"))
    return findings


__all__ = ["CHECK", "check_development_times"]
