""""The same wells" after a step that aimed at a group, not at named wells.

"Add 50 µL of standard to the standard wells. Add 50 µL of tracer to the same wells.",
"Pipette diluent into the NSB wells; then add conjugate to these wells": the second step
goes where the first went, whether that was a list of wells, a role of the layout
(``standards``) or a selection of layout groups ("the NSB wells").  The explicit-wells
memory (``ParseContext.last_wells``) only knows lists; :func:`previous_target` gives the
target of the last step that had one.
"""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, RemoveStep, TransferStep, WashStep
from plateflow.model.selection import WellSelection
from plateflow.parse.context import ParseContext


def previous_target(ctx: ParseContext) -> list[str] | str | WellSelection | None:
    """The wells (list), role or selection of the last step that aimed somewhere; None
    when no step did yet."""
    for draft in reversed(ctx.drafts):
        step = draft.step
        if isinstance(step, TransferStep):
            return list(step.targets) or None
        if isinstance(step, DispenseStep | WashStep | RemoveStep):
            target = step.target
            if isinstance(target, WellSelection):
                return target.model_copy(deep=True)
            return list(target) if isinstance(target, list) else target
    return None
