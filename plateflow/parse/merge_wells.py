"""One dispense written column by column: "Add 50 µL stop solution to column 1", "... to
column 2", ... is one dispense of that liquid to all those wells (the robot groups them
by its heads anyway); the wells stay explicit."""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, RemoveStep, WashStep
from plateflow.parse.context import Draft
from plateflow.parse.reagents import reagent_key


def _same_work(a, b) -> bool:
    if type(a) is not type(b) or not isinstance(a.target, list) or not isinstance(b.target, list):
        return False
    if set(a.target) & set(b.target) or a.volume_ul != b.volume_ul:
        return False
    if isinstance(a, DispenseStep):
        return (a.from_layout == b.from_layout and a.mix_cycles == b.mix_cycles
                and reagent_key(a.reagent) == reagent_key(b.reagent))
    if isinstance(a, WashStep):
        return a.repeats == b.repeats and reagent_key(a.reagent) == reagent_key(b.reagent)
    return isinstance(a, RemoveStep)


def merge_split_targets(drafts: list[Draft]) -> list[Draft]:
    """Consecutive steps doing the same work on disjoint explicit wells become one step."""
    out: list[Draft] = []
    for draft in drafts:
        last = out[-1].step if out else None
        if last is not None and isinstance(draft.step, DispenseStep | WashStep | RemoveStep) \
                and _same_work(last, draft.step):
            last.target = list(last.target) + list(draft.step.target)
            continue
        out.append(draft)
    return out
