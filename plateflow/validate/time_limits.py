"""Time limits between steps, checked on the plan's own clock (check ``plan.time_limit``).

A read the text limits ("within 10 minutes of adding the stop solution",
``ReadStep.within_s``) is timed from the first dispense of the step it names (the last
addition before the read when it names none) to the end of the read's last well, with
the run clock the simulator counts with (plateflow.simulate.clock: the platform's
command durations and, on a robot export, each volume at the script's flow rates).
Over the limit is an error; a PAUSE for a person in between is a warning, because the
plan's clock cannot know how long the person takes.
"""

from __future__ import annotations

import re

from plateflow.compile import rules
from plateflow.compile.developments import developments
from plateflow.model.commands import CommandSequence
from plateflow.model.platform import Platform
from plateflow.model.protocol import DispenseStep, ReadStep, StructuredProtocol
from plateflow.model.quantities import resolve
from plateflow.simulate.clock import command_times
from plateflow.validate.command_index import CommandIndex, command_index
from plateflow.validate.findings import Finding, Location

CHECK = "plan.time_limit"
_FILLER = {"the", "adding", "addition", "of", "reaction", "solution", "reagent", "each",
           "well", "wells", "to", "plate"}


def _stems(text: str) -> set[str]:
    return {w[:4] for w in re.findall(r"[a-z0-9]+", text.lower()) if w not in _FILLER}


def limit_origin(protocol: StructuredProtocol, read: int, named: str | None) -> int | None:
    """The step the limit counts from: the last addition before ``read`` that ``named``
    names (by word stems: "stopping" names "stop solution"), else the last addition."""
    additions = [i for i in range(read) if isinstance(protocol.instrument[i], DispenseStep)]
    if named:
        wanted = _stems(named)
        for i in reversed(additions):
            step = protocol.instrument[i]
            assert isinstance(step, DispenseStep)
            if wanted & _stems(step.reagent):
                return i
    return additions[-1] if additions else None


def _minutes(seconds: float) -> str:
    return f"{seconds / 60:.1f} min" if seconds < 3600 else f"{seconds / 3600:.2f} h"


def check_time_limits(protocol: StructuredProtocol | None, sequence: CommandSequence,
                      platform: Platform, index: CommandIndex | None = None) -> list[Finding]:
    """One finding per read whose stated time limit the plan exceeds or cannot promise
    (``index``: the plan's :class:`CommandIndex`, built here when not given)."""
    if protocol is None:
        return []
    times: list[tuple[float, float]] | None = None
    findings: list[Finding] = []
    for r, read in enumerate(protocol.instrument):
        limit = resolve(read.within_s) if isinstance(read, ReadStep | DispenseStep) else None
        if limit is None:
            continue
        if isinstance(read, DispenseStep):
            findings += _addition_limit(protocol, sequence, platform, r, limit,
                                        index := index or command_index(sequence))
            continue
        assert isinstance(read, ReadStep)
        origin = limit_origin(protocol, r, read.within_of)
        said = f"within {_minutes(limit)}" + (f" of {read.within_of}" if read.within_of else "")
        if origin is None:
            findings.append(Finding(
                criterion="execution_order", severity="warning", check=CHECK,
                location=Location(step=r),
                message=f"the read is to be done {said}, but no addition before it is the "
                        "step that time counts from",
                fix="name the step the time counts from, e.g. 'within 10 min of adding the "
                    "stop solution'"))
            continue
        commands = sequence.commands
        index = index or command_index(sequence)
        first = index.first_of(origin, "DISPENSE", "PAUSE")
        last = index.last_of(r, "ANALYZER_START")
        if first is None or last is None:
            continue
        times = times or command_times(sequence, platform)
        # the end of the read's first pass over the plate (of a kinetic program: the
        # first read; the later ones follow it by the program's interval)
        span = times[last][1] - getattr(commands[last], "program_s", 0.0) - times[first][0]
        steps = f"from step [{origin + 1}] to the read at step [{r + 1}]"
        pauses = index.between("PAUSE", first, last)
        if span > limit:
            findings.append(Finding(
                criterion="execution_order", check=CHECK, location=Location(step=r),
                message=f"the text reads {said}; the plan takes {_minutes(span)} {steps} "
                        + ("(first dispense to the end of the kinetic program's first read)"
                           if read.count > 1 else "(first dispense to the last well read)"),
                fix="dispense the earlier step with a wider head or fewer trips, or read "
                    "sooner; the limit is the kit's, not the robot's"))
        elif pauses:
            findings.append(_pause_warning(f"reads {said}", steps, span, r, pauses[0]))
    return findings


def _addition_limit(protocol: StructuredProtocol, sequence: CommandSequence,
                    platform: Platform, r: int, limit: float,
                    index: CommandIndex) -> list[Finding]:
    """"The conjugate must go in within 10 minutes of the samples": from the named step's
    first dispense to this addition's last well, on the plan's clock."""
    step = protocol.instrument[r]
    assert isinstance(step, DispenseStep)
    said = f"within {_minutes(limit)} of {step.within_of}" if step.within_of else \
        f"within {_minutes(limit)}"
    origin = limit_origin(protocol, r, step.within_of)
    if origin is None:
        return [Finding(
            criterion="execution_order", severity="warning", check=CHECK,
            location=Location(step=r),
            message=f"step [{r + 1}] ({step.reagent}) is to go in {said}, but no addition "
                    "before it is that step",
            fix="name the step the time counts from, e.g. 'within 10 min of the samples'")]
    first = index.first_of(origin, "DISPENSE", "PAUSE")
    ends = [k for k in (index.last_of(r, "DISPENSE"), index.last_of(r, "PAUSE")) if k is not None]
    last = max(ends) if ends else None  # (a by-hand addition is its pause)
    if first is None or last is None:
        return []
    times = command_times(sequence, platform)
    span = times[last][1] - times[first][0]
    steps = f"from step [{origin + 1}] to the last well of step [{r + 1}]"
    if span > limit:
        return [Finding(
            criterion="execution_order", check=CHECK, location=Location(step=r),
            message=f"the text adds {step.reagent} {said}; the plan takes {_minutes(span)} "
                    f"{steps}",
            fix="dispense the earlier step with a wider head or fewer tip changes, or give "
                "the standards and samples by hand (--samples manual); the limit is the "
                "kit's, not the robot's")]
    pauses = index.between("PAUSE", first, last)
    if pauses:
        return [_pause_warning(f"adds {step.reagent} {said}", steps, span, r, pauses[0])]
    return []


def _pause_warning(limited: str, steps: str, span: float, r: int, pause: int) -> Finding:
    """A limit that a pause for a person stands inside: the plan cannot time the person."""
    return Finding(
        criterion="execution_order", severity="warning", check=CHECK,
        location=Location(step=r, command=pause),
        message=f"the text {limited}; a pause for a person stands {steps}, so the plan's "
                f"{_minutes(span)} does not count the time the person takes",
        fix="move the by-hand work before that step, or acknowledge that the person "
            "continues at once")


DEVELOPMENT_CHECK = "plan.pause_in_development"
INCUBATE_RULE = rules.INCUBATE
"""The rule of an incubation the user carries out at a pause (a CO2 incubator)."""


def check_development_pauses(protocol: StructuredProtocol | None,
                             sequence: CommandSequence,
                             index: CommandIndex | None = None) -> list[Finding]:
    """A pause for a person inside a timed development: from a substrate's first dispense to
    the stop or read that ends its incubation, the substrate develops as long as the person
    takes (a tip-rack swap, a refill, a lid by hand)."""
    if protocol is None:
        return []
    steps = protocol.instrument
    findings: list[Finding] = []
    for i, end in developments(protocol):
        step = steps[i]
        assert isinstance(step, DispenseStep)
        commands = sequence.commands
        index = index or command_index(sequence)
        first = index.first_of(i, "DISPENSE")
        stop = index.first_of(end, "DISPENSE", "ANALYZER_START")
        if first is None or stop is None:
            continue
        # a pause that is the incubation itself (the user takes the plate to the CO2
        # incubator for the stated time) is timed by the user: it stretches nothing
        pause = next((k for k in index.between("PAUSE", first, stop)
                      if not (commands[k].rule == INCUBATE_RULE
                              and steps[commands[k].step].op == "incubate")), None)
        if pause is None:
            continue
        message = getattr(commands[pause], "message", "") or "a pause"
        findings.append(Finding(
            criterion="execution_order", severity="warning", check=DEVELOPMENT_CHECK,
            location=Location(step=commands[pause].step, command=pause),
            message=f"command {pause + 1} pauses for a person ('{message[:80]}') while "
                    f"{step.reagent} develops (step [{i + 1}] to step [{end + 1}]): it "
                    "develops as long as the person takes",
            fix="do the by-hand work before the substrate is added (load tips, refill, "
                "cover) or after the stop"))
    return findings
