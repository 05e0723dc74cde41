"""A stated run order of numbered steps ("Run order = 1, 2, 4, 3, 5, 6"): the steps run so.

A text copied with its items misnumbered, or whose numbers other sheets already cite, may
keep its numbering and say the order they run in: "!! Run order = 1, 2, 4, 3, 5, 6", "the
correct order is 1-2-4-3".  Read in the written order, step 4's addition and wait came after
step 3's.  :func:`apply_run_order` finds such a statement (``lexicon/run_order.yaml``) and puts
the plate steps of the numbered items in that order, each item's own steps in theirs; steps
outside those items keep their places.  It does nothing where a number of the order names no
item of the text, or where two lists with plate steps share the numbers.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.sentences import Sentence

_MIN_ITEMS = 3
_ITEM_NUMBER = lazy_re(r"\(?(\d{1,2})[.)]?")


@cache
def _statement() -> re.Pattern[str]:
    data = lexicon("run_order.yaml")
    phrases = "|".join(r"\s+".join(map(re.escape, p.split())) for p in data["phrases"])
    gap = r"\s*(?:,|;|->|→|>|-|–|\bthen\b|\band\b)\s*"
    return re.compile(rf"\b(?:{phrases})\s*(?:is|=|:|-|–)?\s*"
                      rf"(?P<list>\d{{1,2}}(?:{gap}\d{{1,2}}){{{_MIN_ITEMS - 1},}})", re.I)


def run_order(text: str) -> tuple[list[int], int] | None:
    """The item numbers of the text's stated run order and the offset of the statement, or
    None where the text states none (or one that is the written order, or names a number
    twice)."""
    if "order" not in text.lower():
        return None
    match = _statement().search(text)
    if match is None:
        return None
    numbers = [int(n) for n in re.findall(r"\d{1,2}", match.group("list"))]
    if len(set(numbers)) != len(numbers) or numbers == sorted(numbers):
        return None
    return numbers, match.start()


def apply_run_order(ctx: ParseContext, sentences: list[Sentence], text: str) -> None:
    """Put ``ctx.drafts`` of the numbered items in the run order the text states (module
    doc); the drafts stay as they are where it states none."""
    found = run_order(text)
    if found is None or not ctx.drafts:
        return
    order, offset = found
    number = {}  # block -> its item number
    for sentence in sentences:
        mark = _ITEM_NUMBER.fullmatch(sentence.mark.strip()) if sentence.kind == "list" else None
        if mark:
            number[sentence.block] = int(mark.group(1))
    stepped: dict[int, set[int]] = {}
    for draft in ctx.drafts:
        if draft.block in number:
            stepped.setdefault(number[draft.block], set()).add(draft.block)
    if not set(order) <= set(number.values()) or any(len(b) > 1 for b in stepped.values()):
        return
    rank = {item: index for index, item in enumerate(order)}
    slots = [i for i, d in enumerate(ctx.drafts) if number.get(d.block) in rank]
    moved = sorted((ctx.drafts[i] for i in slots), key=lambda d: rank[number[d.block]])
    if [ctx.drafts[i] for i in slots] == moved:
        return
    for slot, draft in zip(slots, moved, strict=True):
        ctx.drafts[slot] = draft
    line = text.count("\n", 0, offset) + 1
    ctx.warn(f"line {line}: the steps run in the order the text states "
             f"({', '.join(map(str, order))}), not in their numbers' order")
