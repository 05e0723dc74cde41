"""Whether a phrase can name a liquid, and the generic names that refer back to one ("the
diluted antibody", "the solution", "it"): the reader's name tests, beside
:mod:`plateflow.parse.reagents` (which cleans a phrase into a name and re-exports these)."""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_NOT_A_NAME = frozenset({
    "even", "well", "more", "less", "sure", "ready", "enough", "up", "out", "off", "plus",
    "extra", "again", "then", "also", "only", "just", "first", "all", "both", "each",
    "sufficient", "appropriate", "before", "after", "above", "below", "repeat", "repeating",
    "process", "procedure", "step", "steps", "cycle", "cycles", "but", "and", "or", "the", "a",
    "an", "of", "to", "in", "on", "at", "for", "with", "by", "it", "them", "this", "that", "time",
    "times", "once", "twice", "here", "there", "now", "use", "used", "using", "aspirate",
    "tap", "dry", "same", "way", "manner", "as", "described", "previously", "necessary",
    "total", "overall", "altogether", "so", "plate", "washed",
})


_NAME_WORD = lazy_re(r"[A-Za-z][A-Za-z0-9+/-]*")


def is_reagent_phrase(phrase: str) -> bool:
    """True for a phrase that can name a liquid ("TMB", "wash buffer", "QC1").

    Clause leftovers such as "well.", "before.", "but 5 cycles", "repeating process"
    or "even" are not names: they would take a reservoir position of their own.
    """
    words = _NAME_WORD.findall(phrase)
    content = [w for w in words if w.lower() not in _NOT_A_NAME and len(w) >= 2]
    if not content:
        return False
    return len(words) <= 10


GENERIC_HEADS = frozenset({
    "antibody", "antibodies", "conjugate", "solution", "reagent", "mixture", "mix", "it",
    "them", "substrate", "enzyme", "detection", "reagents",
})


_LOWER_WORD = lazy_re(r"[a-z]+")


def is_generic(phrase: str) -> bool:
    """True for back-references like "diluted antibody", "the solution", "it"."""
    words = [w for w in _LOWER_WORD.findall(phrase.lower())
             if w not in {"diluted", "the", "prepared", "mixed", "this", "of", "above"}]
    return not words or (len(words) == 1 and words[0] in GENERIC_HEADS)


def resolve_generic(phrase: str, context: str) -> str:
    """Replace a generic back-reference by the context reagent when their heads agree."""
    if not context:
        return phrase
    if not phrase:
        return context
    if not is_generic(phrase):
        return phrase
    words = [w for w in re.findall(r"[a-z]+", phrase.lower()) if w not in {"diluted", "the"}]
    head = words[-1] if words else ""
    if not head or head in {"it", "them", "solution", "mixture", "mix", "reagent"} \
            or head.rstrip("s") in context.lower():
        return context
    return phrase
