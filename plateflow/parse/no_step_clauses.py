"""Clauses with no verb that say something other than a step, from their words alone.

:mod:`plateflow.parse.read_implicit` reads a verbless clause with a volume as an addition and
one with a time as a wait; these ways of saying things are neither.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_DENIED = lazy_re(r"(?:^|[:;])\W*(?:no|not|never)\s+(?:wait\w*|longer|more|later|delay\w*)\b",
                  re.I)
"""A denied wait opening a verbless clause (or what follows its colon) is a limit: "no wait
more than 5 min", "the signal decays: not longer than 10 min"; "30 min RT, no shaking" is
still the wait it states."""
_CAPPED = lazy_re(r"(?:^|[:;])\W*(?:max(?:imum)?\.?|at\s+most)\s+(?:hold\w*|wait\w*|delay\w*|"
                  r"standing|rest\w*|stand(?:ing)?\s+time)\b", re.I)
"""A capped wait opening a verbless clause is a limit, too: "max hold 60 min", "maximum wait
20 min before reading", "at most waiting 5 min": how long the plate may stand, not a step."""
_HELD_IN = lazy_re(r"\b(?:in|sitting\s+in|kept\s+in)\s+(?:about\s+|approx\.?\s+|~\s*)?$", re.I)
"""A volume right after "in" in a clause with no verb is the liquid something is in ("cells
in 100 µL medium", "samples in ~50 µL buffer"), a description of the wells, not a step."""
_VOLUME = r"\d+(?:[.,]\d+)?\s*(?:µ|μ|u|m)?l\b"
_RECIPE = lazy_re(
    r"^\W*(?:(?:a\s+|the\s+)?total\b|(?:per|for)\s+(?:one\s+|each\s+|a\s+|\d+\s+|"
    r"(?:a\s+|the\s+)?whole\s+|full\s+)?(?:\d+[- ]?well\s+)?(?:plates?|runs?|assays?)\b"
    r"(?!.*(?:per|/|each|every|all)\s*wells?\b))|"
    rf"{_VOLUME}\s*=\s*{_VOLUME}[^+]*\+\s*{_VOLUME}|"
    # a well's contents as a sum ("50+5 uL in a 384 well splashes"): what it holds by then
    rf"(?<![\d.,])\d+(?:[.,]\d+)?\s*\+\s*{_VOLUME}", re.I)
"""Amounts made up for the plate, not put in each well: a total ("total 10 mL"), what one
plate or run needs ("Per plate 10.5 mL", "for 2 plates: 21 mL"), a make-up written as a sum
("10.5 mL = 52.5 µL dye + 10.45 mL buffer") or a well's volume as a sum ("50+5 µL in a well");
"for each plate: 100 µL per well" is per well."""

MANNER = (r"(?:(?:very|extra|more|most)\s+)?(?:gently|slowly|carefully|softly|steadily|smoothly|"
           r"dropwise|with\s+care|(?:against|along|onto|on|down)\s+the\s+(?:well\s+)?(?:side|wall)s?"
           r"(?:\s+of\s+the\s+wells?)?)")
_MANNER_ONLY = lazy_re(
    rf"^\W*(?:{MANNER}\b[\s,;]*(?:and\s+)?)+(?:(?:no|without|avoid\w*|(?:taking\s+care\s+)?"
    r"not\s+to\s+(?:make|create|introduce|form))\s+(?:any\s+)?(?:air\s+)?bubbles?\b[\s\W]*)?"
    r"[\s.!]*$",
    re.I)
"""What "pipette" is given when it says how to pipette ("pipette gently, no bubbles", "pipette
slowly and carefully"), not what: the addition it belongs to is already written."""


def denies_a_wait(clause: str) -> bool:
    """"No wait more than 5 min", "the signal decays: not longer than 10 min": a limit."""
    return bool(_DENIED.search(clause) or _CAPPED.search(clause))


def holds_liquid(before_volume: str) -> bool:
    """The words before a clause's first volume end with "in" ("cells in 100 µL medium")."""
    return bool(_HELD_IN.search(before_volume))


def states_a_recipe(clause: str) -> bool:
    """A total, an amount per plate or a make-up sum ("10 mL = 50 µL X + 9.95 mL Y")."""
    return bool(_RECIPE.search(clause))


@cache
def _tip_positions() -> re.Pattern[str]:
    words = trie_alternation(lexicon("no_step_phrases.yaml")["tip_positions"], gap=r"\s+")
    return re_compile(rf"^\W*(?:(?:{MANNER}|{words})\b[\s,;]*(?:and\s+)?)+[\s.!]*$", re.I)


def only_manner(obj: str) -> bool:
    """The verb's object is only how it is done ("gently, no bubbles", "without touching the
    liquid", "slowly at the top of the well"): no liquid, no step."""
    return bool(_MANNER_ONLY.match(obj)) or bool(_tip_positions().match(obj))


@cache
def _hurry() -> re.Pattern[str]:
    data = lexicon("no_step_phrases.yaml")
    speeds = trie_alternation(data["hurry_speeds"], gap=r"\s+")
    tails = trie_alternation(data["hurry_tails"], gap=r"\s+")
    return re_compile(rf"[,;]?\s*\b(?:as|so)\s+(?:{speeds})\s+as\s+(?:{tails})\b", re.I)


def without_hurry(clause: str) -> str:
    """``clause`` without a hurry said as a comparison ("as fast as you can", "as quickly as
    possible", ``lexicon/no_step_phrases.yaml``): its "can" is no modal statement."""
    if " as " not in clause.lower():
        return clause
    return _hurry().sub(" ", clause)


@cache
def _analysis() -> re.Pattern[str]:
    table = lexicon("no_step_phrases.yaml")
    words = trie_alternation([*table["analysis_words"], *table["observed_words"]], gap=r"\s+")
    return re_compile(rf"\b(?:{words})", re.I)


def bounds_an_analysis(clause: str) -> bool:
    """A verbless clause whose time bounds the data of an analysis ("slope from 5-25 min",
    "rate from the first 10 min") or is one seen in the data ("lag ~1 min in all wells"),
    ``lexicon/no_step_phrases.yaml``: no wait."""
    return bool(_analysis().search(clause))
