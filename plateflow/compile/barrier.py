"""Evaporation-barrier wells: the outer ring a run fills with water or PBS is no assay well.

"Fill the outer wells with 200 µL PBS to limit evaporation": a robot engineer fills those
wells once and then leaves them alone.  A plate washer or a pipetting head that washed them
would suck the PBS out (the barrier is gone) and fill them with wash buffer; a plate-wide
addition would put conjugate, substrate and stop solution into wells nobody reads.  So a
dispense of a plain liquid (``barrier_wells.yaml``) into the plate's outer ring, into wells
that no other step names and that are no assay wells of the layout (a layout that leaves
them empty, or no layout at all), makes them barrier wells:

* on the default layout (no layout given: every well one pooled sample) they leave the
  layout's wells, so every later step aimed at a group ("all wells", "the samples") and
  every wash and removal skips them;
* on a layout that leaves them empty, the layout already keeps them out of every group;

and either way the run's assumptions say so (``source`` :data:`BARRIER_SOURCE`), in
commands.txt, structured.txt's review and the console.
"""

from __future__ import annotations

import re
from functools import cache
from importlib import resources

from plateflow.model.layout import PlateLayout, WellRole
from plateflow.model.protocol import DispenseStep, StructuredProtocol
from plateflow.model.quantities import resolve
from plateflow.model.well_ranges import wells_text
from plateflow.yamlio import safe_load

BARRIER_SOURCE = "evaporation barrier"
"""``Assumption.source`` of the line naming a step's barrier wells."""


@cache
def _data() -> dict:
    return safe_load(resources.files("plateflow.compile").joinpath(
        "barrier_wells.yaml").read_text("utf-8"))


@cache
def _liquid_re() -> re.Pattern[str]:
    words = sorted(_data()["liquids"], key=len, reverse=True)
    return re.compile(r"\b(?:" + "|".join(re.escape(w) for w in words) + r")\b", re.I)


def _ring(layout: PlateLayout) -> set[str]:
    plate = layout.plate
    last_row, last_column = plate.rows - 1, plate.columns - 1
    out = set()
    for well in plate.wells():
        row, column = plate.position(well)
        if row in (0, last_row) or column in (0, last_column):
            out.add(well)
    return out


def _named(step: object) -> set[str]:
    """Wells a step names in a well list."""
    out: set[str] = set()
    for attr in ("target", "sources", "targets"):
        value = getattr(step, attr, None)
        if isinstance(value, list):
            out.update(w.upper() for w in value)
    return out


def barrier_steps(protocol: StructuredProtocol, layout: PlateLayout) -> dict[int, list[str]]:
    """Step index -> the barrier wells that dispense fills (see the module doc)."""
    ring = _ring(layout)
    roles = {w.well: w.role for w in layout.wells}
    data = _data()
    found: dict[int, list[str]] = {}
    for index, step in enumerate(protocol.instrument):
        if not isinstance(step, DispenseStep) or step.from_layout or not isinstance(
                step.target, list) or not step.target or not _liquid_re().search(step.reagent):
            continue
        wells = [w.upper() for w in step.target]
        if not set(wells) <= ring:
            continue
        if not layout.is_default and any(roles.get(w, WellRole.EMPTY) is not WellRole.EMPTY
                                         for w in wells):
            continue  # the layout makes them assay wells: the person said so
        said = (step.span.text if step.span else "").lower()
        if len(set(wells)) < data["ring_fraction"] * len(ring) and not any(
                word in said for word in data["purpose_words"]):
            continue
        others = set().union(*(_named(s) for i, s in enumerate(protocol.instrument)
                               if i != index))
        if others & set(wells):
            continue  # another step puts something else there, or takes from them
        found[index] = wells
    return found


def set_aside(protocol: StructuredProtocol, layout: PlateLayout
              ) -> tuple[PlateLayout, dict[int, str]]:
    """The layout the compiler aims group steps with (the default layout less its barrier
    wells), and step index -> the assumption line for each barrier fill."""
    steps = barrier_steps(protocol, layout)
    if not steps:
        return layout, {}
    barrier = {w for wells in steps.values() for w in wells}
    notes = {}
    for index, wells in steps.items():
        step = protocol.instrument[index]
        volume = resolve(step.volume_ul)  # type: ignore[union-attr]
        amount = f"{volume:g} µL of " if volume is not None else ""
        where = ("" if layout.is_default else ", which the layout leaves empty")
        reagent = step.reagent  # type: ignore[union-attr]
        notes[index] = (f"wells {wells_text(wells)}{where} hold {amount}{reagent} as an "
                        "evaporation barrier: no assay wells, so no later reagent, wash or "
                        "removal goes to them (their liquid stays)")
    if layout.is_default:  # (a new layout: a copy would keep the old one's cached lookups)
        layout = PlateLayout(plate=layout.plate, name=layout.name, is_default=True, wells=[
            w for w in layout.wells if w.well not in barrier])
    return layout, notes
