"""Steps that refer to other steps by number: "Repeat steps 4-6", "repeat step 3 twice".

The reader records which list item each step number opens (:func:`note_step_number`);
:func:`repeat_steps` copies the plate steps of the named items, in their order, once per
repeat.  A repeat over space ("repeat step 29 for all columns") is not a repeat in time
and is left to the other rules.
"""

from __future__ import annotations

import re

from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_repeats
from plateflow.parse.restated_counts import restates

_STEP_RANGE = lazy_re(
    r"\bsteps?\s*#?\s*(?P<a>\d{1,3})(?P<ad>\.\d{1,2})?(?:\s*(?:-|–|to|through|and|&)\s*"
    r"(?:step\s*)?(?P<b>\d{1,3})(?P<bd>\.\d{1,2})?)?\b", re.I)
_OVER_SPACE = lazy_re(r"\bfor\s+(?:all|each|every|the\s+(?:remaining|other|rest))\b|"
                         r"\bfor\s+the\s+(?:next|other)\s+(?:columns?|rows?|wells?|plates?)\b",
                         re.I)
_MORE_ROUNDS = lazy_re(r"\b(\d{1,2}|one|two|three|four|five)\s+(?:more|additional|further)\s+"
                          r"(?:rounds?|cycles?|times|repeats?|repetitions?)\b", re.I)
_NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5}
_MARK_NUMBER = lazy_re(r"^(?:step\s*)?(\d{1,3})[.):]?$", re.I)
_SUBSTEP_NUMBER = lazy_re(r"^(?:step\s*)?(\d{1,3}\.\d{1,2})[.):]?$", re.I)


_REPEAT_DESCRIBED = lazy_re(
    r"^\s*repeat\s+(?!steps?\b)(?:the\s+|this\s+)?(?P<what>[^.;:]{2,80}?)\s*,?\s+"
    r"(?:(?:as\s+)?(?:described|given|done|performed)\s+)?(?:in|under|at|of|from)\s+"
    r"(?P<ref>steps?\s*#?\s*\d{1,3}(?:\.\d{1,2})?(?:\s*(?:-|–|to|and)\s*\d{1,3})?)"
    r"(?P<rest>\s*(?:above|before|earlier)?\s*[.;]?\s*)$", re.I)
"""A repeat that names the work and then its step: "Repeat the aspiration and wash described
in step 4", "Repeat the washing as in step 3", "Repeat the incubation of step 2"."""


def repeat_by_step(text: str) -> str | None:
    """ "Repeat the aspiration and wash described in step 4." as "Repeat step 4.": the named
    work is that step's (read apart, "and wash" became a wash of its own), or None."""
    match = _REPEAT_DESCRIBED.match(text) if "step" in text.lower() else None
    if match is None or _OVER_SPACE.search(text):
        return None
    return f"Repeat {match.group('ref')}."


_SUBSTITUTED = lazy_re(
    r"^(?P<repeat>\s*repeat\s+steps?\s*#?\s*\d[^,;]*?)\s*,?\s*(?:but|with|using)\s+"
    r"(?P<new>.+?)\s+(?:in\s+place\s+of|instead\s+of|rather\s+than)\s+(?:the\s+)?"
    r"(?P<old>[^.;]+?)\s*[.;]?\s*$", re.I)


def substituted_repeat(text: str) -> tuple[str, str, str] | None:
    """ "Repeat steps 4-6, but add 100 µL of conjugate in place of the sera": (the repeat,
    the addition that replaces one, the liquid it replaces), or None."""
    if "repeat" not in text.lower():
        return None
    match = _SUBSTITUTED.match(text)
    if match is None:
        return None
    return match.group("repeat").strip() + ".", match.group("new").strip(), match.group("old")


def replaced_index(drafts: list[Draft], old: str) -> int | None:
    """Which of the repeated ``drafts`` the substitution replaces: the addition of the liquid
    it names ("in place of the sera"), else the first addition."""
    additions = [i for i, d in enumerate(drafts) if d.step.op == "dispense"]
    words = [w for w in re.findall(r"[a-z]{3,}", old.lower()) if w not in {"the", "and"}]
    for index in additions:
        reagent = getattr(drafts[index].step, "reagent", "").lower()
        if any(w[:4] in reagent for w in words):
            return index
    return additions[0] if additions else None


def note_step_number(ctx: ParseContext, mark: str, block: int) -> None:
    """Remember that list item ``mark`` ("4.", "Step 4", sub-step "3.2") is block ``block``."""
    if not mark:
        return
    found = _MARK_NUMBER.match(mark.strip())
    if found:
        ctx.step_blocks[int(found.group(1))] = block  # the latest list with that number
        return
    sub = _SUBSTEP_NUMBER.match(mark.strip())
    if sub:
        ctx.substep_blocks[sub.group(1)] = block


def step_range_blocks(ctx: ParseContext, match: re.Match[str]) -> list[int | None] | None:
    """The blocks of the list items a "steps N-M" / "steps 3.1-3.3" match names, or None
    for a range that is backwards or too long to be a repeat."""
    first, last = int(match.group("a")), int(match.group("b") or match.group("a"))
    if match.group("ad"):  # sub-steps of one step: "steps 3.1-3.3"
        low = int(match.group("ad")[1:])
        high = int((match.group("bd") or match.group("ad"))[1:])
        if last != first or high < low or high - low > 20:
            return None
        return [ctx.substep_blocks.get(f"{first}.{n}") for n in range(low, high + 1)]
    if last < first or last - first > 20:
        return None
    return [ctx.step_blocks.get(n) for n in range(first, last + 1)]


def repeated_drafts(ctx: ParseContext, clause: str, current_block: int) -> list[Draft] | None:
    """The drafts to run again for "repeat steps N-M" (times the repeat count), or None."""
    match = _STEP_RANGE.search(clause)
    if match is None or _OVER_SPACE.search(clause):
        return None
    blocks = step_range_blocks(ctx, match)
    if blocks is None or any(b is None or b == current_block for b in blocks):
        return None
    chosen = [d for d in ctx.drafts if d.block in set(blocks)]
    if not chosen:
        return None
    # "repeat steps 2-3 twice", "for 2 more washes, steps 7 and 8 are repeated"
    # ("(4 washes of 300 uL)" restates the named wash's own count: one copy, not four)
    washing = any(d.step.op == "wash" for d in chosen)
    counts = [h for h in find_repeats(clause) if h.role in {"plain", "more"}
              and not (match.start() <= h.start < match.end())
              and not restates(clause, h, washing)]
    times = int(counts[0].value) if counts and isinstance(counts[0].value, float) else 1
    rounds = _MORE_ROUNDS.search(clause)
    if not counts and rounds:
        times = _NUMBER_WORDS.get(rounds.group(1).lower()) or int(rounds.group(1))
    return chosen * max(1, min(times, 10))
