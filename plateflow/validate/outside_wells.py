"""Wells a run fills outside the layout miss every later "all wells" step (check
``layout.outside``).

"All wells" is the layout's used wells.  A text that fills named wells the layout leaves
out ("2 µL of 5 % DMSO to columns 1, 2 and 24", the controls) and then adds "stop solution to
all wells" stops every layout well but not those: the controls are read unstopped, and the
run looked complete.  A warning names the wells, the steps that filled them and the step
that passes them by; evaporation-barrier wells (a plain liquid in the outer ring, which
plate-wide steps rightly skip: ``compile/barrier.py``) are left out of it.
"""

from __future__ import annotations

from plateflow.compile.barrier import barrier_steps
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import DispenseStep, StructuredProtocol
from plateflow.model.well_ranges import wells_text
from plateflow.simulate.result import SimulationResult, WellLedger
from plateflow.validate.findings import Finding, Location

CHECK = "layout.outside"
_DRY_UL = 0.05  # what an emptied well may keep in the ledger's arithmetic


def check_outside_wells(layout: PlateLayout, protocol: StructuredProtocol | None,
                        simulation: SimulationResult | None) -> list[Finding]:
    """The warning of the module doc for the first "all wells" addition that misses them."""
    if protocol is None or simulation is None or not simulation.ok or layout.is_default:
        return []
    used = set(layout.used_wells())
    barrier = {w for wells in barrier_steps(protocol, layout).values() for w in wells}
    outside = [ledger for well, ledger in simulation.wells.items()
               if well not in used and well not in barrier]
    if not outside:
        return []
    for index, step in enumerate(protocol.instrument):
        if not (isinstance(step, DispenseStep) and step.target == "all"
                and not step.from_layout):
            continue
        # Only wells that still hold liquid when the step runs: a multi-channel wash fills
        # and empties the unused wells of its columns, which end dry and need nothing.
        filled = {ledger.well: first for ledger in outside
                  if (first := _holding_since(ledger, index)) is not None}
        missed = sorted(filled, key=lambda w: layout.plate.position(w)[::-1])  # by column
        if not missed:
            continue
        firsts = sorted({filled[w] + 1 for w in missed})
        return [Finding(
            criterion="completeness", severity="warning", check=CHECK,
            location=Location(step=index, wells=missed[:8]),
            message=f"wells {wells_text(missed)} hold liquid from step(s) "
                    f"{', '.join(f'[{s}]' for s in firsts)} but are not in the layout, so "
                    f"step [{index + 1}] ({step.reagent} to all wells) does not reach them",
            fix="add those wells to the layout (a role such as control or blank) so that "
                "'all wells' includes them, or name the wells the step goes to")]
    return []


def _holding_since(ledger: WellLedger, index: int) -> int | None:
    """The first step that filled a well still holding liquid before step ``index``."""
    held = 0.0
    first: int | None = None
    for entry in ledger.entries:
        if entry.step is None or entry.step >= index:
            continue
        held += entry.volume_ul if entry.kind == "add" else -entry.volume_ul
        if entry.kind == "add" and first is None:
            first = entry.step
    return first if held > _DRY_UL else None
