"""The identity of a liquid across spellings: :func:`reagent_key` ("1X Wash Buffer" and
"diluted wash buffers" are one liquid; "PBS with 0.1 % Tween 20 (PBST)" is PBST).

Reagent names are compared by their key wherever the parser merges steps, reuses a
volume stated elsewhere or assigns reservoirs.  :mod:`plateflow.parse.reagents`, which
reads the names out of the text, re-exports it.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.memo import short_text_cache

_KEY_DROP = frozenset({
    "the", "a", "an", "of", "diluted", "dilute", "prepared", "working", "strength", "solution",
    "mixed", "fresh", "freshly", "1x", "final", "concentrated", "stock", "each",
    "all", "per", "well", "your", "ready", "to", "use", "ready-to-use", "1", "x",
})


_COMPOSITION = lazy_re(r"\((?=[^()]*(?:\d|%|\bin\s)|\s*[A-Z][A-Z0-9-]{1,8}\s*\))[^()]*\)")
"""A parenthesis that only says what a liquid is made of, or its acronym: "(0.05% Tween in
PBS)", "(PBST)"; a qualifier such as "(control medium, no virus)" names another liquid."""


_DECORATION = lazy_re(
    r"\s*\((?:stop\s+solution|blanks?|standards?|samples?|controls?|1x|working)\)\s*$", re.I)


_PLURAL_LOOKALIKE = lazy_re(r"(?:ss|us|is|os)$")


def _singular(word: str) -> str:
    """ "buffers" -> "buffer", "antibodies" -> "antibody"; acronyms ("PBS", "TBS") stay."""
    if len(word) < 4 or not word.isalpha() or _PLURAL_LOOKALIKE.search(word):
        return word
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith("s") and re.search(r"[aeiouy]", word[:-1]):
        return word[:-1]
    return word


_COUNT_X = lazy_re(r"\d+x")


_ALNUM = lazy_re(r"[A-Za-z0-9]")


_ACRONYM = lazy_re(r"\(\s*([A-Z][A-Z0-9-]{1,8})\s*\)")


_KEY_TOKEN = lazy_re(r"[a-z0-9%+/.-]+(?:'{1,2}(?![a-z]))?")
"""A word of a name, with the primes that end a designator ("reagent a'")."""


@short_text_cache()
def reagent_key(name: str) -> str:
    """Identity of a liquid across spellings ("1X Wash Buffer" = "diluted wash buffers").

    Case, "1X"/"working strength"/"diluted"/"fresh", plural forms and a trailing
    decoration in parentheses ("(stop solution)", "(blanks)") do not make another liquid.
    """
    core = _DECORATION.sub("", name.strip())
    acronym = _ACRONYM.search(core)
    if acronym:
        return acronym.group(1).lower()  # "PBS with 0.1 % Tween 20 (PBST)" is PBST
    bare = _COMPOSITION.sub(" ", core)
    if _ALNUM.search(bare):
        core = bare  # "PBS-T (0.05% Tween in PBS)" and "PBS-T" are one liquid
    words = _KEY_TOKEN.findall(core.lower())
    last = len(words) - 1
    kept = [_singular(w) for i, w in enumerate(words)
            if (w not in _KEY_DROP or (w == "a" and 0 < i == last))  # "Reagent A" is no article
            and not _COUNT_X.fullmatch(w)]
    return " ".join(kept) or " ".join(words)
