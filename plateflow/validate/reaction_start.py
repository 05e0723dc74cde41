"""A reaction started by an addition to every well: its spread on the plan's clock.

An addition that starts a reaction ("add the substrate to all wells as fast as possible",
then a kinetic read) starts it in the first well when the robot reaches that well and in
the last when it reaches the last: the spread, first well to last, is the stagger of every
well's start.  The plan's clock (plateflow.simulate.clock: the platform's command
durations) gives it; the check ``plan.reaction_start`` weighs it against what the text
allows:

* an explicit limit ("within 60 s across the plate": ``DispenseStep.spread_s``) the
  spread exceeds is an error;
* an addition right before a kinetic read (``ReadStep.count`` > 1), with only a shake, a
  lid or a hand step between, whose spread exceeds the read's interval is a warning: the
  first wells have reacted for several read intervals before the first read;
* an addition the text asks for "as fast as possible" (``DispenseStep.promptly``) whose
  spread exceeds ``prompt_addition_s`` of ``limits.yaml`` is a warning.

Each names the seconds and the fix: a head that fills the plate in fewer trips, or the
person adding the liquid at a pause and starting the read at once.  An addition by hand
(a pause) is the person's to time, and not checked here.
"""

from __future__ import annotations

from plateflow.model.commands import CommandSequence
from plateflow.model.platform import Platform
from plateflow.model.protocol import DispenseStep, ReadStep, StructuredProtocol
from plateflow.model.quantities import resolve
from plateflow.simulate.clock import command_times
from plateflow.validate.command_index import CommandIndex, command_index
from plateflow.validate.findings import Finding, Location
from plateflow.validate.limits import limits_table

CHECK = "plan.reaction_start"
_BETWEEN = frozenset({"shake", "lid", "hand"})
"""Steps that may stand between a reaction's start and its kinetic read: the read still
follows the start at once (an incubation or another liquid does not)."""


def _kinetic_read(protocol: StructuredProtocol, i: int) -> ReadStep | None:
    """The kinetic read that follows addition ``i`` at once, or None."""
    for step in protocol.instrument[i + 1:]:
        if isinstance(step, ReadStep):
            return step if step.count > 1 and resolve(step.interval_s) else None
        if step.op not in _BETWEEN:
            return None
    return None


def _seconds(value: float) -> str:
    return f"{value:.0f} s" + (f" ({value / 60:.1f} min)" if value >= 120 else "")


def check_reaction_start(protocol: StructuredProtocol | None, sequence: CommandSequence,
                         platform: Platform, index: CommandIndex | None = None) -> list[Finding]:
    """The findings of the module doc, one per addition at most (``index``: the plan's
    :class:`CommandIndex`, built here when not given)."""
    if protocol is None:
        return []
    prompt_s = limits_table()["prompt_addition_s"]
    times: list[tuple[float, float]] | None = None
    findings: list[Finding] = []
    for i, step in enumerate(protocol.instrument):
        if not isinstance(step, DispenseStep):
            continue
        limit = resolve(step.spread_s)
        read = _kinetic_read(protocol, i)
        if limit is None and read is None and not step.promptly:
            continue
        index = index or command_index(sequence)
        first, last = index.first_of(i, "DISPENSE"), index.last_of(i, "DISPENSE")
        if first is None or last is None:
            continue  # added by hand at a pause: the person's time, not the plan's
        times = times or command_times(sequence, platform)
        spread = times[last][1] - times[first][0]
        finding = _weigh(step, i, spread, limit, read, prompt_s, platform)
        if finding is not None:
            findings.append(finding)
    return findings


def _weigh(step: DispenseStep, i: int, spread: float, limit: float | None,
           read: ReadStep | None, prompt_s: float, platform: Platform) -> Finding | None:
    """The one finding of addition ``i`` whose wells span ``spread`` seconds, or None."""
    interval = resolve(read.interval_s) if read is not None else None
    said = f"step [{i + 1}] adds {step.reagent}"
    took = f"the plan takes {_seconds(spread)} from its first well to its last"
    if read is not None and interval and spread > interval:
        took += f", longer than the read interval ({_seconds(interval)})"
        window = (read.count - 1) * interval
        if spread > window:
            took += f" and the whole kinetic read ({_seconds(window)})"
    if limit is not None and spread > limit:
        return _finding("error", i, f"{said} within {_seconds(limit)} across the plate; "
                        f"{took}", platform)
    if limit is not None:
        return None  # the stated limit holds: it is the text's own measure
    if read is not None and interval and spread > interval:
        return _finding("warning", i, f"{said} to start the reaction of the kinetic read "
                        f"after it{', as fast as possible' if step.promptly else ''}; {took}: "
                        f"each well's reaction starts at its own time, the first "
                        f"{spread:.0f} s before the last", platform)
    if step.promptly and spread > prompt_s:
        return _finding("warning", i, f"{said} as fast as possible; {took}", platform)
    return None


def _finding(severity: str, i: int, message: str, platform: Platform) -> Finding:
    widest = platform.handlers.liquid_handler.widest_head()
    return Finding(
        criterion="execution_order", severity=severity, check=CHECK,
        location=Location(step=i), message=message,
        fix=f"start the reaction with a head that fills the plate in fewer trips (the widest "
            f"here, '{widest.name}', has {widest.channels} channel(s)), or have a person add "
            "it at a pause with a multichannel pipette or a plate-wide head and start the "
            "read at once (in structured.json a hand step in its place: the robot pauses)")
