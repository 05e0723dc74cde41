"""A wash written as its cycle: empty the wells, fill them with wash liquid, soak, counted.

protocols.io and notebook texts spell one wash cycle out as sub-steps ("Flick out the
liquid." / "Add 250 µL PBS-T to each well." / "Soak 1 min.") and then count the cycles
("Repeat steps 3.1-3.3 twice", "repeat 2 more times", "Do this 3 times in total").  Read
step by step that is an emptying, an addition and a wait, copied once per repeat; the
plate gets one wash of that many cycles with that liquid, volume and soak.

* :func:`repeat_cycle` (while reading a repeat clause) finds the cycle the repeat names -
  its steps by number, or the emptying, addition and soak just before - and records the
  count on it instead of copying the steps;
* :func:`fold_wash_cycles` (a pass of :func:`~plateflow.parse.reorder.finalize`) makes each
  counted cycle one :class:`WashStep`, and so each cycle written out in full with a wash
  liquid (``lexicon/wash_cycles.yaml``) that is emptied again; a bare "Wash the plate:"
  heading right above the cycle is that wash, not one more, and a "Wash 3 times:" above one
  spelled-out cycle takes its liquid, volume and soak.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import DispenseStep, IncubateStep, LidStep, RemoveStep, WashStep
from plateflow.model.quantities import resolve
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_repeats, find_volumes
from plateflow.parse.references import _STEP_RANGE, step_range_blocks

_ROOM_TEMPERATURE_MAX_C = 25.0
"""A soak stands on the bench: a wait heated above this is an incubation of its own."""


@cache
def _lexicon() -> tuple[frozenset[str], frozenset[str], float]:
    data = lexicon("wash_cycles.yaml")
    return (frozenset(data["liquids"]), frozenset(data.get("counted_liquids") or ()),
            float(data["longest_soak_s"]))


def wash_liquid_words() -> frozenset[str]:
    """The words of a liquid that washes (``lexicon/wash_cycles.yaml``), lower case."""
    return _lexicon()[0]


def _words(name: str) -> set[str]:
    return set(re.findall(r"[a-z0-9]+(?:-[a-z0-9]+)*", name.lower()))


def is_wash_liquid(name: str, counted: bool = False) -> bool:
    """True when ``name`` is a liquid that washes (``counted``: the text counts the cycle,
    which makes a plain "buffer" one too)."""
    liquids, counted_liquids, _ = _lexicon()
    words = _words(name)
    return bool(words & liquids or (counted and words & counted_liquids))


def is_soak(step) -> bool:
    """A short wait on the bench, unshaken: the soak of a wash cycle."""
    if not isinstance(step, IncubateStep) or step.shake_rpm is not None:
        return False
    seconds = resolve(step.duration_s) if step.duration_s is not None else None
    temperature = resolve(step.temperature_c) if step.temperature_c is not None else None
    return bool(seconds) and 0 < seconds <= _lexicon()[2] and (
        temperature is None or temperature <= _ROOM_TEMPERATURE_MAX_C)


def _is_addition(draft: Draft, counted: bool) -> bool:
    step = draft.step
    return isinstance(step, DispenseStep) and not step.from_layout and \
        is_wash_liquid(step.reagent, counted)


def named_cycle(drafts: list[Draft]) -> Draft | None:
    """The addition of ``drafts`` when they are one wash cycle (emptying, one addition of a
    wash liquid, at most one soak after it), else None."""
    steps = [d for d in drafts if not isinstance(d.step, LidStep)]
    additions = [d for d in steps if isinstance(d.step, DispenseStep)]
    if len(additions) != 1 or not _is_addition(additions[0], counted=True):
        return None
    if not any(isinstance(d.step, RemoveStep) for d in steps):
        return None
    after = steps[steps.index(additions[0]) + 1:]
    waits = [d for d in steps if isinstance(d.step, IncubateStep)]
    if len(waits) > 1 or any(not is_soak(d.step) or d not in after for d in waits):
        return None
    if any(not isinstance(d.step, DispenseStep | RemoveStep | IncubateStep) for d in steps):
        return None
    return additions[0]


def tail_cycle(drafts: list[Draft]) -> Draft | None:
    """The addition of the cycle that ends ``drafts`` (an emptying, an addition of a wash
    liquid, perhaps a soak and an emptying after it), else None."""
    index = len(drafts) - 1
    while index >= 0 and isinstance(drafts[index].step, RemoveStep | LidStep):
        index -= 1
    if index >= 0 and is_soak(drafts[index].step):
        index -= 1
    if index < 1 or not _is_addition(drafts[index], counted=True):
        return None
    before = index - 1
    while before >= 0 and isinstance(drafts[before].step, LidStep):
        before -= 1
    return drafts[index] if before >= 0 and isinstance(drafts[before].step, RemoveStep) else None


def cycle_rounds(clause: str, total_only: bool = False) -> int:
    """How many cycles a repeat clause makes in all: "twice"/"2 more times" after the first
    (3), "3 times in total" (3); ``total_only``: a plain count is the total ("do this 3
    times"). A repeat with no count is one more round (2)."""
    numbers = _STEP_RANGE.search(clause)
    hits = [h for h in find_repeats(clause) if isinstance(h.value, float) and not (
        numbers and numbers.start() <= h.start < numbers.end())]
    if not hits:
        return 2
    hit = hits[0]
    count = max(1, min(int(hit.value), 20))
    return count if hit.role == "total" or total_only else count + 1


def repeat_cycle(ctx: ParseContext, clause: str, block: int, total_only: bool = False) -> bool:
    """Record the count of a repeated wash cycle on its addition; True when the clause was one.

    The cycle is the list items the clause names by number ("repeat steps 3.1-3.3 twice"),
    or - when it names none the reader knows - the emptying, addition and soak just before.
    """
    numbers = _STEP_RANGE.search(clause)
    if numbers is not None:
        blocks = step_range_blocks(ctx, numbers)
        if blocks and all(b is not None and b != block for b in blocks):
            chosen = [d for d in ctx.drafts if d.block in set(blocks)]
            addition = named_cycle(chosen) if chosen else None
            if addition is None:
                return False  # named steps that are no wash cycle: the other repeat rules
            addition.cycle_rounds = cycle_rounds(clause, total_only)
            return True
    addition = tail_cycle(ctx.drafts)
    if addition is None or addition.cycle_rounds is not None:
        return False
    addition.cycle_rounds = cycle_rounds(clause, total_only)
    return True


def _soak_after(drafts: list[Draft], index: int) -> int | None:
    after = index + 1
    while after < len(drafts) and isinstance(drafts[after].step, LidStep):
        after += 1
    return after if after < len(drafts) and is_soak(drafts[after].step) else None


def _is_heading_wash(draft: Draft) -> bool:
    """ "3. Wash the plate:" above its cycle: a wash with no volume, liquid or count."""
    step = draft.step
    return isinstance(step, WashStep) and step.volume_ul is None and not draft.named and \
        step.soak_s is None and not find_repeats(draft.clause) and not find_volumes(draft.clause)


_INTRODUCES = lazy_re(r":\s*$|\bas\s+follows\b|\beach\s+time\b|\bas\s+below\b|"
                      r"\bin\s+the\s+following\s+way\b", re.I)
"""A wash that introduces the cycle spelled out under it: "Wash 3 times:", "... as follows"."""


_CYCLE_LABEL = lazy_re(r"^\s*(?:each|every|per|one|a)\s+(?:wash\s+)?(?:cycle|wash|round)\s*[:,-]",
                       re.I)
"""A sentence that spells out the cycle of the wash before it: "Each cycle: aspirate ..."."""


def _spell_out(out: list[Draft], draft: Draft, soak: int | None, drafts: list[Draft]) -> bool:
    """Give the wash just before (an emptying may stand between) the cycle ``draft`` spells
    out, when that wash introduces it and states no liquid or volume of its own."""
    index = len(out) - 1
    while index >= 0 and isinstance(out[index].step, RemoveStep | LidStep):
        index -= 1
    wash = out[index].step if index >= 0 else None
    introduced = _INTRODUCES.search(out[index].clause) if index >= 0 else None
    if not isinstance(wash, WashStep) or wash.volume_ul is not None or out[index].named or \
            not (introduced or _CYCLE_LABEL.match(draft.span.text or "")) or \
            not _is_addition(draft, counted=True):
        return False
    step = draft.step
    wash.volume_ul, wash.reagent, out[index].named = step.volume_ul, step.reagent, True
    if soak is not None:
        wash.soak_s = drafts[soak].step.duration_s
    return True


def fold_wash_cycles(drafts: list[Draft]) -> list[Draft]:
    """Each counted wash cycle, and each written-out cycle of a wash liquid, is one wash."""
    out: list[Draft] = []
    skip: set[int] = set()
    for index, draft in enumerate(drafts):
        if index in skip:
            continue
        step = draft.step
        if step.op != "dispense":  # (the op string: cheaper than a type test, most steps)
            out.append(draft)
            continue
        emptied_before = bool(out) and out[-1].step.op in ("remove", "wash")
        if step.from_layout or (draft.cycle_rounds is None and not emptied_before):
            out.append(draft)  # (most additions: no count and nothing emptied just before)
            continue
        soak = _soak_after(drafts, index)
        if draft.cycle_rounds is None and _spell_out(out, draft, soak, drafts):
            if soak is not None:
                skip.add(soak)
            continue  # "Wash 3 times: / flick out / add 250 µL PBS-T / soak 1 min": its cycle
        after = (soak if soak is not None else index) + 1
        emptied_after = after < len(drafts) and isinstance(drafts[after].step, RemoveStep)
        written_out = draft.cycle_rounds is None and emptied_before and emptied_after and \
            _is_addition(draft, counted=False)
        if draft.cycle_rounds is None and not written_out:
            out.append(draft)
            continue
        wash = WashStep(repeats=draft.cycle_rounds or 1, volume_ul=step.volume_ul,
                        reagent=step.reagent, target=step.target, span=step.span,
                        soak_s=drafts[soak].step.duration_s if soak is not None else None,
                        warnings=[w for w in step.warnings if not w.startswith("no volume")])
        heading = len(out) - 1
        while heading >= 0 and isinstance(out[heading].step, RemoveStep | LidStep):
            heading -= 1
        if heading >= 0 and _is_heading_wash(out[heading]):
            del out[heading]  # "Wash the plate:" names the wash its sub-steps spell out
        out.append(Draft(step=wash, span=draft.span, clause=draft.clause, plate_cue=True,
                         block=draft.block, total=draft.total,
                         extra_repeats=draft.extra_repeats))
        if soak is not None:
            skip.add(soak)
    return out
