"""Cell-culture incubations (tier 5): "37 °C, 5% CO2, 24 h" runs in the lab's incubator.

The deck's heating plate or temperature module holds a temperature but no CO2 atmosphere
or humidity, and a day on the open deck would dry the wells and kill the cells.  An
incubation whose text names a CO2 atmosphere or a cell-culture incubator
(``IncubateStep.atmosphere``, read with ``parse/lexicon/incubators.yaml``) becomes a
PAUSE: the user moves the plate into the incubator for the stated time and brings it
back, and an assumption line says so on the console.  The robot's clock does not run
the incubation (the person does), so the plan never holds the plate on the deck for it.

"Return the plate to the incubator" names an incubator and nothing else: in a cell assay
(wells over cells, or a CO2 incubation up to this step) it is the cell-culture
incubator, and a step that states no temperature runs at 37 °C (an assumption line says
so); elsewhere a bare "incubator" is no cell-culture one and the incubation stays an
ordinary one on the deck.
"""

from __future__ import annotations

from plateflow.compile import rules
from plateflow.compile.context import CompileContext
from plateflow.model.commands import Pause
from plateflow.model.protocol import IncubateStep
from plateflow.model.quantities import Range

INCUBATOR_SOURCE = "cell-culture incubator"
"""``Assumption.source`` of an incubation handed to the lab's incubator."""

CELL_CULTURE_C = 37.0
"""A cell-culture incubator's temperature, for a step over cells that states none."""

BARE = "incubator"
"""``IncubateStep.atmosphere`` of a text that names an incubator and nothing more."""

_GASES = ("co2", "co₂", "co 2", "carbon dioxide")


def cell_assay(ctx: CompileContext) -> bool:
    """Cells on the plate (a seeded start), or a CO2 incubation before or at this step."""
    if ctx.over_cells:
        return True
    return any(isinstance(s, IncubateStep) and s.atmosphere
               and any(g in s.atmosphere.lower() for g in _GASES)
               for s in ctx.protocol.instrument[:ctx.step + 1])


def goes_to_the_incubator(ctx: CompileContext, step: IncubateStep) -> bool:
    """Whether the incubation runs in the lab's cell-culture incubator (module doc)."""
    named = (step.atmosphere or "").strip().lower()
    if not named:
        return False
    return named != BARE or cell_assay(ctx)


def _span(seconds: float) -> str:
    """``86400`` -> ``24 h``, ``5400`` -> ``1 h 30 min``, ``90`` -> ``1 min 30 s``."""
    whole = round(seconds)
    hours, rest = divmod(whole, 3600)
    minutes, secs = divmod(rest, 60)
    parts = [f"{n} {unit}" for n, unit in ((hours, "h"), (minutes, "min"), (secs, "s")) if n]
    return " ".join(parts) or "0 s"


def _temperature(stated: float | Range | None) -> str:
    if stated is None:
        return ""
    if isinstance(stated, Range):
        return f" at {stated.min:g}-{stated.max:g} °C"
    return f" at {stated:g} °C"


def _said_time(step: IncubateStep, seconds: float) -> str:
    """The incubator time as the text gives it: the person, not the robot, keeps it, so a
    range stays a range ("8 h to 24 h (overnight)", "3 h to 4 h"), not its shortest end."""
    said = step.duration_s
    if not isinstance(said, Range) or said.max is None or said.min is None or \
            said.max <= said.min:
        return _span(seconds)
    span = f"{_span(said.min)} to {_span(said.max)}"
    return f"{span} ({said.label})" if said.label else span


def in_the_incubator(ctx: CompileContext, step: IncubateStep, seconds: float,
                     stated: float | Range | None) -> None:
    """The plate goes to the cell-culture incubator at a pause for ``seconds``."""
    named = step.atmosphere or "CO2 incubator"
    parts = named.split(", ")
    kind = next((p for p in parts if "incubator" in p.lower()), "CO2 incubator")
    rest = [p for p in parts if p != kind]
    where = f"{kind} ({', '.join(rest)})" if rest else kind
    time = _said_time(step, seconds)
    if stated is None and cell_assay(ctx):
        stated = CELL_CULTURE_C
        ctx.assume("temperature_c", CELL_CULTURE_C, "°C",
                   f"temperature not stated: the cells go back into the {where} at "
                   f"{CELL_CULTURE_C:g} °C, the cell-culture temperature (state it to "
                   "change it)", source=INCUBATOR_SOURCE)
    message = (f"Move the plate into the {where}{_temperature(stated)} for {time}, then "
               "bring it back onto the deck and continue")
    ctx.emit(Pause, rules.INCUBATE, message=message, plate_away=True)
    ctx.assume("atmosphere", named, "",
               f"the text names {named}: the deck has no CO2 incubator, so the run pauses "
               f"and the user incubates the plate in the {where} for {time} (a step by "
               "hand)", source=INCUBATOR_SOURCE)
