"""A transfer between plates, well to well, that the run does not hold (check
``plates.transfer_by_hand``).

"Transfer 50 µL of supernatant from wells B2-G11 of the cell plate to the same wells of the
assay plate" moves each well's own liquid into its twin.  The run has one plate on the deck
and draws a layout liquid from one source well (a tube, a source-plate well) per name, so
such a step either pools the replicate wells of one sample into one source or asks a person
to refill a source plate in another order: the transfer itself, done by hand.  Unless the
compiler held the source plate on the deck, well for well (:mod:`plateflow.compile.
source_plates`: bioforge's 96-well source plate beside a 96-well plate) and the plan drew
each well from its twin, the step is a warning (NEEDS REVIEW) that names it and the wells
that would share a source.
"""

from __future__ import annotations

from plateflow.compile.source_plates import twin_position
from plateflow.model.commands import (
    Aspirate,
    CommandSequence,
    Dispense,
    PlateWells,
    ReservoirPosition,
)
from plateflow.model.layout import PlateLayout, WellRole
from plateflow.model.platform import Platform
from plateflow.model.protocol import DispenseStep, StructuredProtocol
from plateflow.model.well_ranges import wells_text
from plateflow.validate.findings import Finding, Location

CHECK = "plates.transfer_by_hand"


def check_plate_transfers(protocol: StructuredProtocol | None, layout: PlateLayout,
                          sequence: CommandSequence | None,
                          platform: Platform) -> list[Finding]:
    """One warning per dispense whose liquid comes well by well from another plate, unless
    the plan drew every well from the same well of a source plate on the deck."""
    if protocol is None:
        return []
    findings: list[Finding] = []
    for index, step in enumerate(protocol.instrument):
        if not isinstance(step, DispenseStep) or not step.per_well_from:
            continue
        if sequence is not None and _from_twins(sequence, index, platform, layout):
            continue  # (compile.source_plates: the source plate stands on the deck)
        shared = _shared_sources(layout, step.target) if step.from_layout else []
        pooled = (f"; replicate wells would share one source well ({shared[0]} ...)"
                  if shared else "")
        findings.append(Finding(
            criterion="completeness", severity="warning", check=CHECK,
            location=Location(step=index, line=step.span.line if step.span else None),
            message=f"the transfer between plates (each well of the {step.per_well_from} "
                    "to the same well of the run's plate) is done by "
                    "hand: the run holds one plate and draws each layout liquid from one "
                    f"source, not from the {step.per_well_from}'s own wells{pooled}",
            fix=f"move the liquid from the {step.per_well_from} well to well by hand (a fresh "
                "tip each well) before the run, and state what the assay plate then holds "
                "instead of the step ('the assay plate holds 50 µL of supernatant per well')"))
    return findings


def _from_twins(sequence: CommandSequence, step: int, platform: Platform,
                layout: PlateLayout) -> bool:
    """Whether every well step ``step`` dispenses into was drawn, by the aspiration before
    it, from the source-plate position of the same well."""
    drawn: int | None = None
    seen = False
    for command in sequence.commands:
        if command.step != step:
            continue
        if isinstance(command, Aspirate):
            source = command.source
            drawn = source.position if isinstance(source, ReservoirPosition) else None
        elif isinstance(command, Dispense) and isinstance(command.dest, PlateWells):
            for well in command.dest.wells:
                if drawn is None or drawn != twin_position(platform.reservoir, layout.plate,
                                                           well):
                    return False
            seen = True
    return seen


def _shared_sources(layout: PlateLayout, target: str | list[str]) -> list[str]:
    """Per layout liquid given to several of the ``target`` wells, those wells (``"B2-D2"``)."""
    chosen = set(target) if isinstance(target, list) else None  # ("all": the used wells)
    wells: dict[str, list[str]] = {}
    for item in layout.wells:
        if item.role is not WellRole.EMPTY and (chosen is None or item.well in chosen):
            wells.setdefault(item.liquid(), []).append(item.well)
    return [wells_text(group) for group in wells.values() if len(group) > 1]
