"""Passes over the draft steps that turn the text's pieces of a wash into washes.

Texts spread one wash over several sentences ("Add 300 µL wash buffer. Dump out and pat
dry. Repeat 3 more times") and unroll or restate it.  Here wash liquid added and then
removed becomes one wash, "repeat N more times" / "for a total of N" / "as before" set its
count, a remove around a wash is absorbed, and identical consecutive washes merge.  The
passes run from :func:`plateflow.parse.reorder.finalize`.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep, HandStep, RemoveStep, WashStep
from plateflow.parse.context import Draft, next_draft, previous_draft
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_repeats
from plateflow.parse.reagents import reagent_key


def _is_wash_liquid(step) -> bool:
    return isinstance(step, DispenseStep) and not step.from_layout and \
        "wash" in step.reagent.lower()


def fold_wash_dispenses(drafts: list[Draft]) -> list[Draft]:
    """Wash liquid added and then emptied (or repeated) is one wash."""
    out: list[Draft] = []
    skip_index: set[int] = set()
    for index, draft in enumerate(drafts):
        if index in skip_index:
            continue
        step = draft.step
        if _is_wash_liquid(step):
            following = next_draft(drafts, index)
            removes = following is not None and isinstance(drafts[following].step, RemoveStep)
            if removes or draft.total or draft.extra_repeats:
                wash = WashStep(repeats=1, volume_ul=step.volume_ul, reagent=step.reagent,
                                span=step.span, warnings=[w for w in step.warnings
                                                          if not w.startswith("no volume")])
                out.append(Draft(step=wash, span=draft.span, clause=draft.clause,
                                 plate_cue=True, total=draft.total,
                                 extra_repeats=draft.extra_repeats))
                if removes:
                    skip_index.add(following)
                    out[-1].total = out[-1].total or drafts[following].total
                    out[-1].extra_repeats += drafts[following].extra_repeats
                continue
        out.append(draft)
    return out


def apply_wash_counts(drafts: list[Draft]) -> list[Draft]:
    """"repeat ... for a total of N", "N more times", "as before"/"again"."""
    out: list[Draft] = []
    last_wash: WashStep | None = None
    tap: Draft | None = None  # the hand step after the last wash that had one ("tap dry")
    for number, draft in enumerate(drafts):
        step = draft.step
        if isinstance(step, HandStep) and out and last_wash is not None and \
                out[-1].step is last_wash:
            tap = draft
        if isinstance(step, RemoveStep) and (draft.total or draft.extra_repeats) and last_wash:
            # "dump out ... repeat 3 more times" attached to the emptying after a wash
            if draft.total:
                last_wash.repeats = draft.total
            last_wash.repeats += draft.extra_repeats
        if not isinstance(step, WashStep):
            out.append(draft)
            continue
        if draft.inherit and last_wash is not None and not find_repeats(draft.clause):
            step.repeats = last_wash.repeats
        if draft.inherit and last_wash is not None and step.soak_s is None:
            step.soak_s = last_wash.soak_s
        if last_wash is not None and not draft.detail:
            if step.volume_ul is None and last_wash.volume_ul is not None:
                step.volume_ul = last_wash.volume_ul
                step.warnings.append("volume not stated: using the previous wash's volume")
            if not draft.named:
                step.reagent = last_wash.reagent
        if draft.total:
            step.repeats = draft.total
        step.repeats += draft.extra_repeats
        if draft.more and last_wash is not None and out and out[-1].step is last_wash:
            last_wash.repeats += draft.more
            continue
        out.append(draft)
        if draft.inherit and tap is not None and not (
                number + 1 < len(drafts) and isinstance(drafts[number + 1].step, HandStep)):
            # "wash as in step 3", whose wash ends by tapping the plate dry: that too (the
            # tap of the last wash that had one: a wash named by its step may lie further back)
            copy = tap.step.model_copy(deep=True, update={"span": draft.span})
            out.append(Draft(step=copy, span=draft.span, clause=draft.clause, plate_cue=True))
        if draft.detail and last_wash is not None and out[-2:-1] and out[-2].step is last_wash:
            # "Wash by filling each well with 400 µL" tells how the wash before it is done
            # (merge_washes joins them): a later "wash as in step 4" copies that wash, its
            # count and this volume, not one cycle of the detail
            if last_wash.volume_ul is None:
                last_wash.volume_ul = step.volume_ul
            continue
        last_wash = step
    return out


def absorb_removes(drafts: list[Draft]) -> list[Draft]:
    """A wash empties the wells first and leaves them empty: no separate remove around it."""
    out: list[Draft] = []
    for index, draft in enumerate(drafts):
        if isinstance(draft.step, RemoveStep):
            following = next_draft(drafts, index)
            if following is not None and isinstance(drafts[following].step, WashStep | RemoveStep):
                continue
            before = previous_draft(out, len(out)) if out else None
            if before is not None and isinstance(out[before].step, WashStep):
                continue
        out.append(draft)
    return out


def merge_washes(drafts: list[Draft]) -> list[Draft]:
    """Consecutive washes with one liquid and one volume are one wash with summed repeats."""
    out: list[Draft] = []
    for draft in drafts:
        step = draft.step
        if isinstance(step, WashStep) and draft.detail and out and isinstance(out[-1].step,
                                                                              WashStep):
            last = out[-1].step
            last.volume_ul = last.volume_ul if last.volume_ul is not None else step.volume_ul
            if draft.named and not out[-1].named:
                last.reagent = step.reagent
                out[-1].named = True
            continue
        if isinstance(step, WashStep) and out and isinstance(out[-1].step, WashStep):
            last = out[-1].step
            same_liquid = (reagent_key(last.reagent) == reagent_key(step.reagent)
                           or not draft.named or not out[-1].named)
            same_volume = last.volume_ul is None or step.volume_ul is None or \
                last.volume_ul == step.volume_ul
            if same_liquid and same_volume:
                last.repeats += step.repeats
                if last.volume_ul is None:
                    last.volume_ul = step.volume_ul
                if not out[-1].named and draft.named:
                    last.reagent = step.reagent
                    out[-1].named = True
                continue
        out.append(draft)
    return out


_RINSE_LIQUID = lazy_re(r"\b(?:pbs|tbs|saline|buffer|water|h2o|wash)\b", re.I)


def fold_rinses(drafts: list[Draft]) -> list[Draft]:
    """ "Add 50 µL PBS ... and then remove it" in one sentence is a wash with that liquid."""
    out: list[Draft] = []
    skip: set[int] = set()
    for index, draft in enumerate(drafts):
        if index in skip:
            continue
        step = draft.step
        following = next_draft(drafts, index)
        if isinstance(step, DispenseStep) and not step.from_layout and following is not None \
                and isinstance(drafts[following].step, RemoveStep) \
                and drafts[following].span.start == draft.span.start \
                and _RINSE_LIQUID.search(step.reagent):
            wash = WashStep(repeats=1, volume_ul=step.volume_ul, reagent=step.reagent,
                            span=step.span, warnings=list(step.warnings))
            out.append(Draft(step=wash, span=draft.span, clause=draft.clause, plate_cue=True,
                             block=draft.block))
            skip.add(following)
            continue
        out.append(draft)
    return out
