"""The reader's conditions of a read: its temperature (check ``plan.reader_temperature``).

"Read fluorescence at 37 °C" needs a reader whose chamber holds 37 °C
(``modules.reader.temperature_c`` of the platform file).  A read at room temperature needs
nothing; a temperature outside what the reader holds, or any temperature on a reader with
no temperature control, is an error naming the read: the plan cannot keep the assay's
temperature while it measures.
"""

from __future__ import annotations

from plateflow.model.commands import CommandSequence
from plateflow.model.platform import Platform
from plateflow.validate.command_index import CommandIndex, command_index
from plateflow.validate.findings import Finding, Location

CHECK = "plan.reader_temperature"
ROOM_C = (18.0, 25.0)
"""A reader without temperature control stands in the room: these need no setting."""


def check_reader_temperature(sequence: CommandSequence, platform: Platform,
                             commands: CommandIndex | None = None) -> list[Finding]:
    """One finding per read whose temperature the platform's reader cannot hold
    (``commands``: the plan's :class:`CommandIndex`, built here when not given)."""
    held = platform.modules.reader.temperature_c
    findings: list[Finding] = []
    reads = (commands or command_index(sequence)).rare.get("ANALYZER_START", [])
    for index in reads:
        command = sequence.commands[index]
        wanted = getattr(command, "temperature_c", None)
        if wanted is None or ROOM_C[0] <= wanted <= ROOM_C[1]:
            continue
        if held is not None and held.min <= wanted <= held.max:
            continue
        can = (f"holds {held.min:g} to {held.max:g} °C" if held is not None
               else "has no temperature control (it reads at room temperature)")
        step = command.step
        findings.append(Finding(
            criterion="parameter_accuracy", check=CHECK,
            location=Location(step=step, command=index),
            message=f"step [{(step or 0) + 1}] reads at {wanted:g} °C, but the reader of "
                    f"platform {platform.id} {can}",
            fix="read on a platform whose reader holds that temperature, or correct the "
                "temperature in the text"))
    return findings
