""""Stop shaking", "stop the shaker", "stop the timer", "stop when the wells are brown": a stop
that ends an activity or a device, or says only when the wait ends
(``lexicon/stop_objects.yaml``), not a stop solution added to the wells."""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes

_WITH_LIQUID = lazy_re(r"\b(?:with|using|by\s+adding|by\s+the\s+addition)\b", re.I)


@cache
def _object() -> re.Pattern[str]:
    data = lexicon("stop_objects.yaml")
    words = trie_alternation(data["objects"], gap=r"[\s-]+")
    moments = trie_alternation(data["moments"], gap=r"\s+")
    return re_compile(rf"^\s*(?:(?:the\s+|all\s+|any\s+)?(?:[\w-]+\s+){{0,2}}?(?:{words})|"
                      rf"(?:{moments}))\b", re.I)


def stops_no_reaction(obj: str) -> bool:
    """True when the object of a "stop" verb is an activity or a device ("shaking", "the
    plate shaker", "the timer") or only a moment ("when the wells are brown") and no liquid
    goes in (no volume, no "with"/"by adding")."""
    if find_volumes(obj) or _WITH_LIQUID.search(obj):
        return False
    return bool(_object().match(obj))


def restates_stop(obj: str, sentence_start: int, drafts: list) -> bool:
    """True when a stop clause that adds no liquid (no volume, no "with"/"by adding") follows
    a stop solution added in the same sentence: "Add 50 µL stop liquid to every well, the
    reaction is terminated" says what the addition does, not a second addition.

    ``drafts``: the steps read so far (:class:`~plateflow.parse.context.Draft`)."""
    if find_volumes(obj) or _WITH_LIQUID.search(obj) or not drafts:
        return False
    last = drafts[-1]
    reagent = getattr(last.step, "reagent", "") or ""
    return last.span.start == sentence_start and last.step.op == "dispense" and \
        "stop" in reagent.lower()
