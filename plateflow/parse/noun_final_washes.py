""""1x PBS wash 100 ul", "PBS rinse: 200 µL x3": a calendar's or a notebook's wash written as a
noun after its liquid (and its count), with the volume after it.  The readers know the verb
first ("wash 1x with PBS, 100 ul") and read the noun-first note "PBS wash 100 ul" as the
addition of a liquid called "PBS wash", or, after a comma, as more of the step before ("aspirate
DCFDA, 1x PBS wash 100 ul": no wash at all), so each such clause is said verb first.

Only a clause (at the sentence's start or after a comma or semicolon) of at most three words
of a liquid, "wash" or "rinse", and a volume right after is rewritten: "Wash buffer 300 µL"
(the liquid's own name), "Plate wash 300 µL" (labware, no liquid) and "then wash 100 µL"
(the verb) are left alone.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import NUMBER
from plateflow.parse.steps import _LIQUID_CONDITIONS
from plateflow.parse.verbs import ADVERBS, lemma

_NOUN_FINAL = lazy_re(
    r"(?P<lead>^\s*|[,;]\s+)(?P<count>\d{1,2}\s*[x×]\s+)?"
    r"(?P<liquid>(?:[A-Za-z][\w/+%.-]*\s+){1,3}?)(?:wash|rinse)\s*[:=-]?\s*"
    rf"(?=(?P<volume>{NUMBER}\s*(?:µ|μ|u|m)[lL]\b))", re.I)
_NOT_LIQUID = frozenset({"plate", "plates", "well", "wells", "strip", "strips", "the", "a", "an",
                         "each", "all", "every", "final", "last", "first", "second", "next",
                         "one", "more", "another", "to", "and", "or", "with", "of"})
"""Words that are no wash liquid's: labware, articles, an order of washes ("Final wash")."""


def _liquid(words: str) -> bool:
    """``words`` name a liquid: no verb, adverb, labware or article among them."""
    for word in words.split():
        low = word.lower()
        if low in _LIQUID_CONDITIONS:
            continue  # "warm PBS wash": how the liquid is kept
        if low in _NOT_LIQUID or low in ADVERBS or (low.isalpha() and lemma(low)):
            return False
    return True


def _said_verb_first(match: re.Match[str]) -> str:
    liquid = match.group("liquid").strip()
    if not _liquid(liquid):
        return match.group(0)
    count = (match.group("count") or "").strip()
    verb = "Wash" if not match.group("lead").strip() else "wash"
    return f"{match.group('lead')}{verb} {count + ' ' if count else ''}with {liquid}, "


def noun_final_washes_verb_first(text: str) -> str:
    """``text`` with each "[N x] <liquid> wash <volume>" clause said "wash [N x] with <liquid>,
    <volume>"; other text unchanged."""
    if "wash" not in text and "rinse" not in text and "Wash" not in text and "Rinse" not in text:
        return text  # (most sentences)
    return _NOUN_FINAL.sub(_said_verb_first, text)
