"""The culture of cells seeded before the run is no step of the run.

"Cells: HepG2, seeded the day before ...", then "Exposure: 48 h at 37 °C / 5 % CO2, compounds
added by acoustic transfer", then "1. Add 10 µL resazurin ...": the cells grew (and took
their compound) in the culture incubator before the text's own plate work begins.  An
incubation in a culture incubator or atmosphere (``IncubateStep.atmosphere``), or one of
hours (:data:`CULTURE_S`), that comes
before every liquid step of the plate, on a plate whose start says cells were seeded
before the run ("the day before", "yesterday": :mod:`plateflow.parse.plate_start`), is
that culture: listed as manual work, not waited out by the robot.  Methods prose that
tells its own seeding ("cells were seeded ...; plates were incubated overnight") keeps it.
Once the run has put or taken liquid, a CO2 wait is the run's own ("Return the plate to
the incubator for 48 h (37 °C, 5 % CO2)").
"""

from __future__ import annotations

from plateflow.model.protocol import IncubateStep, LidStep, ManualStep
from plateflow.model.quantities import resolve
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.plate_start import said_before_the_run

CULTURE_S = 4 * 3600
"""A wait this long before the run adds anything is the cells' culture, said with or without
its incubator ("Exposure: 48 h at 37 °C, compounds added by pin tool")."""


def _seeded_before(ctx: ParseContext) -> bool:
    """The text says cells were already in the wells when the run starts."""
    return any(start.on and start.how == "seeded" and said_before_the_run(start.text)
               for start in ctx.plate_start)  # "were seeded ... and incubated": the text's own


def drop_prior_culture(drafts: list[Draft], ctx: ParseContext) -> list[Draft]:
    """``drafts`` less the culture incubations before the run's first liquid step, each
    moved to ``ctx.manual`` with its own words (a pure pass when no cells were seeded)."""
    if not drafts or not _seeded_before(ctx):
        return drafts
    culture: list[Draft] = []
    for draft in drafts:
        step = draft.step
        if isinstance(step, LidStep):
            continue
        if not isinstance(step, IncubateStep) or (
                step.atmosphere is None and (resolve(step.duration_s) or 0) < CULTURE_S):
            break  # the run's own work starts here ("equilibrate 30 min at RT" is its own)
        culture.append(draft)
    if not culture:
        return drafts
    for draft in culture:
        ctx.manual.append(ManualStep(
            text=" ".join(draft.clause.split()), section="plate setup", span=draft.span))
    dropped = {id(d) for d in culture}
    return [d for d in drafts if id(d) not in dropped]


__all__ = ["drop_prior_culture"]
