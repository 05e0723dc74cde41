"""Stated values the robot cannot run as written: too small a volume, too long a time.

* ``limits.volume`` (error): a volume below the smallest one the platform pipettes
  (``tips.min_volume_ul`` of the platform file, else the smallest ``min_ul`` of its pipette
  sets or heads, else ``min_volume_ul`` of ``limits.yaml``).  "0.01 µL" is a typo or a
  wrong unit; the robot would run it as a dispense of nothing.
* ``limits.duration`` (error): a command waits or shakes longer than ``max_duration_s``
  of ``limits.yaml`` (14 days).  Incubation and shaking steps are bounded tighter by their
  assay family (``assay.ranges``); this bound catches the commands of a direct mapping,
  which has no steps.

Each finding names the step (as ``structured.txt`` numbers it) or the command, the value
and the limit.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

from plateflow.model.commands import CommandSequence
from plateflow.model.platform import Platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.model.quantities import format_amount, resolve
from plateflow.validate.findings import Finding, Location
from plateflow.yamlio import safe_load

VOLUME_FIELDS = {"dispense": "volume_ul", "transfer": "volume_ul", "remove": "volume_ul",
                 "wash": "volume_ul"}
"""The step field that holds a pipetted volume, per op."""


@lru_cache(maxsize=1)
def limits_table() -> dict[str, float]:
    """``limits.yaml``: ``min_volume_ul`` and ``max_duration_s``."""
    text = resources.files("plateflow.validate").joinpath("limits.yaml").read_text("utf-8")
    return {k: float(v) for k, v in safe_load(text).items()}


def smallest_volume(platform: Platform) -> tuple[float, str]:
    """(µL, whose limit it is) for the smallest volume ``platform`` pipettes."""
    stated = platform.tips.min_volume_ul
    if stated is not None:
        return stated, f"the {platform.id} pipette"
    if platform.backend is not None and platform.backend.pipette_sets:
        spec = min((p for s in platform.backend.pipette_sets for p in s.pipettes),
                   key=lambda p: p.min_ul)
        return spec.min_ul, f"the smallest {platform.id} pipette ({spec.name})"
    heads = [h for h in platform.handlers.liquid_handler.heads if h.min_ul is not None]
    if heads:
        head = min(heads, key=lambda h: h.min_ul or 0.0)
        return float(head.min_ul or 0.0), f"the {head.name} head of {platform.id}"
    return limits_table()["min_volume_ul"], "a pipette (plateflow's floor for a platform " \
        "that states no minimum)"


def _duration(seconds: float) -> str:
    days = seconds / 86400
    if days >= 365:
        return f"{seconds:g} s, about {days / 365.25:,.0f} years"
    return f"{seconds:g} s, about {days:,.1f} days" if days >= 1 else f"{seconds:g} s"


def check_limits(protocol: StructuredProtocol | None, sequence: CommandSequence | None,
                 platform: Platform) -> list[Finding]:
    """The steps' volumes, and (with no protocol: a direct mapping) the commands' volumes
    and times, against the limits (see the module doc); one finding per step or command."""
    low, whose = smallest_volume(platform)
    findings: list[Finding] = []
    if protocol is not None:
        for i, step in enumerate(protocol.instrument):
            field = VOLUME_FIELDS.get(step.op)
            value = getattr(step, field, None) if field else None
            number = resolve(value) if value is not None else None
            if number is None or number >= low - 1e-9:
                continue
            span = getattr(step, "span", None)
            findings.append(Finding(
                criterion="physical", check="limits.volume",
                location=Location(step=i, line=span.line if span else None),
                message=f"step [{i + 1}] ({step.op}) pipettes {format_amount(value, 'µL')} "
                        f"per well, below the {low:g} µL that {whose} takes",
                fix="check the volume and its unit in the text (µL, mL), or use a platform "
                    "whose pipette takes this volume"))
        return findings
    if sequence is None:
        return findings
    longest = limits_table()["max_duration_s"]
    for index, command in enumerate(sequence.commands):
        volume = getattr(command, "volume_ul", None)
        seconds = getattr(command, "seconds", None)
        if seconds is None:
            seconds = getattr(command, "duration_s", None)
        where = Location(command=index, step=command.step)
        if isinstance(volume, float | int) and volume < low - 1e-9:
            findings.append(Finding(
                criterion="physical", check="limits.volume", location=where,
                message=f"command #{index + 1} ({command.op}) moves {volume:g} µL, below the "
                        f"{low:g} µL that {whose} takes",
                fix="check the volume and its unit in the text (µL, mL)"))
        if isinstance(seconds, float | int) and seconds > longest:
            findings.append(Finding(
                criterion="physical", check="limits.duration", location=where,
                message=f"command #{index + 1} ({command.op}) lasts {_duration(seconds)}, "
                        f"longer than any plate protocol step (at most {_duration(longest)})",
                fix="check the time and its unit in the text (s, min, h, days)"))
    return findings
