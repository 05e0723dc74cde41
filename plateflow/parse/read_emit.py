"""Turning a clause into a draft step: one part of the sentence reader
(:class:`~plateflow.parse.sentence_reader.SentenceReader`).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    RemoveStep,
    TransferStep,
    WashStep,
)
from plateflow.model.selection import WellSelection
from plateflow.parse.clauses import (
    _mask_parens,
)
from plateflow.parse.context import Draft
from plateflow.parse.excluded_wells import aimed_wells
from plateflow.parse.lazy import lazy_re
from plateflow.parse.read_patterns import (
    PLATE_RE,
    destination,
)
from plateflow.parse.same_wait import is_the_same_wait
from plateflow.parse.same_wells import previous_target
from plateflow.parse.text_map import map_wells, with_map_role
from plateflow.parse.wells import bracketed_wells, line_wells, well_reference, without_order

_WELLS_NAMED = lazy_re(r"\bwells?\b[^()]{0,30}?\((\s*(?:columns?|rows?|wells?)\s[^()]{1,40})\)",
                       re.I)
"""The wells a bracket names after them: "the wells with cells (column 1 to 10)"."""
_DRAWN_FROM = lazy_re(
    r"\bfrom\s+(?:the\s+)?(?:wells?\s+)?(?P<wells>[A-P]\d{1,2}(?:\s*(?:,|and|&)\s*[A-P]\d{1,2})*)"
    r"(?![\w-])")
"""The wells a liquid is drawn from: "aspirated from G1", "from wells G1 and G2"."""


class StepEmitter:
    """Turning a clause into a draft step: the draft with its span and flags, and the explicit
    wells it aims at. A mixin of the sentence reader; it uses the reader's ``ctx``,
    ``span``, ``sentence`` and its clause helpers.
    """

    def _emit(self, step, clause: str, **flags) -> Draft:
        if isinstance(step, IncubateStep) and is_the_same_wait(self.ctx.drafts, step, clause):
            return self.ctx.drafts[-1]  # "Leave the lid on for the 30 min": that incubation
        step.span = self.span
        if isinstance(step, DispenseStep | RemoveStep | WashStep):
            self._aim(step, clause)
        elif isinstance(step, TransferStep) and step.targets:
            self.ctx.last_wells = list(step.targets)
            self.ctx.named_wells.update(step.targets)
        flags.setdefault("title", getattr(self, "title", False))
        draft = Draft(step=step, span=self.span, clause=clause,
                      plate_cue=bool(PLATE_RE.search(_mask_parens(clause))),
                      block=self.sentence.block, **flags)
        self.ctx.add_draft(draft)
        self.ctx.tube_context = False
        return draft

    def _aim(self, step, clause: str) -> None:
        """Explicit wells of a step: named ("wells B2-G11", "row B", "columns 1-2") or
        referred to ("the same wells": the last step's; "the remaining wells": the plate's
        wells no step named yet)."""
        ctx = self.ctx
        wells = step.target if isinstance(step.target, list) else []
        if not wells:
            where = _mask_parens(clause)
            if isinstance(step, DispenseStep):
                where = destination(where) or where
            aimed = aimed_wells(without_order(where), ctx.grid)
            if isinstance(aimed, WellSelection):
                if step.target == "all":
                    step.target = aimed  # "to every well except A1 and A2"
                return
            wells = aimed or line_wells(without_order(where), ctx.grid)
            if not wells and ctx.map_labels:  # "into the S wells" of the text's plate map
                wells = map_wells(where, ctx.map_labels)
                if wells and isinstance(step, DispenseStep):
                    step.reagent = with_map_role(step.reagent, where, ctx.map_labels,
                                                 ctx.map_roles)
            if not wells and isinstance(step, DispenseStep) and "(" in clause and not (
                    isinstance(step.target, WellSelection) and step.target.exclude):
                # "standard (A1-E2), blank (F1-F2)"; not "every well except the blanks (col
                # 12)": the builder read that bracket as the wells left out
                wells = bracketed_wells(clause, ctx.grid)
            if not wells and isinstance(step, RemoveStep | WashStep) and "(" in clause and (
                    named := _WELLS_NAMED.search(clause)):
                # "from the wells with cells (columns 1-10)": the bracket names those wells
                wells = line_wells(named.group(1), ctx.grid)
            if not wells and isinstance(step, RemoveStep) and (drawn := _DRAWN_FROM.search(where)):
                # "100 µL is aspirated from G1 and discarded": a single well a liquid is taken
                # from is a transfer's source elsewhere; emptied to waste, it is the target
                wells = line_wells(drawn.group("wells"), ctx.grid)
            reference = well_reference(where) if not wells else None
            if reference == "same":
                before = previous_target(ctx)  # the wells, role or groups of the step before
                if before is not None and not isinstance(before, list):
                    if step.target == "all" or isinstance(getattr(step, "target", None), list):
                        step.target = before
                    return
                wells = list(before or ctx.last_wells)
            elif reference == "remaining" and ctx.named_wells:
                wells = [w for w in ctx.grid.wells() if w not in ctx.named_wells]
        wells = [w for w in wells if ctx.grid.holds(w)]
        if wells:
            step.target = wells
            ctx.last_wells = wells
            ctx.named_wells.update(wells)
