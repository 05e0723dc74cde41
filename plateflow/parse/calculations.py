"""Worked calculations in a protocol ("(1.5 mg/mL × 15 mL) / 918 mg/mL = 0.0245 mL"): the
author shows how an amount was found; no step of the run is in them."""

from __future__ import annotations

import re

from plateflow.parse.clauses import _mask_parens, is_base_verb_start
from plateflow.parse.lazy import lazy_re

_ARITHMETIC = lazy_re(
    r"(?:\d|\)|(?<=\d)\s?[µμumn]?[lLgM])\s*[*×÷+]\s*[\d(]|\)\s*/\s*[\d(]|\d\s*/\s*\(")
"""An operator between numbers or brackets ("1.5 * 15", "(…) / 918"); a plain "1/100" or
"x5" is a dilution or a count, not arithmetic."""


_TALLY = lazy_re(
    r"\b\d+\s*[x×*]\s*\d+(?:[.,]\d+)?\s*[µμu][lL]\b[^;.]{0,40}?(?:->|→|=>|⇒|=|,)\s*~?\s*"
    r"\d+(?:[.,]\d+)?\s*(?:[µμu]|m)?[lL]\b")
"""A count of wells times a volume, carried to a total ("192 x 10 µL -> 3 mL", "96 × 50 µl =
4.8 ml"; the reader's cleaning may have made the arrow a comma): the author sums what a
reservoir must hold; a wash "3 x 300 µL" has no total."""


_DEFINITION = lazy_re(
    r"=\s*(?:the\s+)?(?:slope|mean|average|median|ratio|difference|sum|rate|change|"
    r"percentage|fraction|log|quotient|increase|decrease)\b", re.I)
"""A quantity defined from the data ("Activity = slope of A405 vs time"): analysis, no step."""


def is_calculation(text: str) -> bool:
    """True for a sentence that computes ("A = B × C", "… / 918 mg/mL = 0.0245 mL").

    An instruction that only quotes a result ("Add 245 µL (= 0.0245 mL) of oil") is not one:
    the sentence must not open with a verb, and it must compute (a chain of two "=" outside
    brackets, or an operator between numbers).
    """
    if _TALLY.search(text) and not is_base_verb_start(text.lstrip("-•*> \t")):
        return True  # "enzyme 192 x 10 µL -> 3 mL": wells times a volume, to a total
    if "=" not in text:
        return False
    masked = _mask_parens(text)
    if "=" not in masked or is_base_verb_start(text.lstrip("-•*> \t")):
        return False  # "wash x5 (more washes = less background)": a remark in brackets
    # "position 2 = blank", "S0 = 0 ng/mL" name things; a calculation computes
    # ("S0 = 0 ng/mL, S1 = 1 ng/mL" is a list of names; "A = B × C = D" is a chain)
    # an operator inside a remark ("columns in pairs (3+4, 5+6)") pairs things; it computes
    # only where the bracket is itself an operand ("(2 mg/mL * 10 mL) / 800")
    joined = _JOINED_LINES.sub(" ", text) if "+" in text else text  # ("rows A+H = 200 µL")
    return bool(re.search(r"=[^=,;]*=", masked) or _ARITHMETIC.search(_REMARKS.sub(_hollow, joined))
                or _DEFINITION.search(masked))


_JOINED_LINES = lazy_re(r"\b(?:columns?|cols?\.?|rows?)\s+[A-P\d]{1,2}(?:\s*\+\s*[A-P\d]{1,2})+\b",
                        re.I)
"""Plate lines joined by "+" ("columns 1+12", "rows A + H"): two lines named, no sum."""


_REMARKS = lazy_re(r"\(([^()]*)\)")
_SUM = lazy_re(r"\s*\d[\d.]*(?:\s*[*×÷+/x]\s*\d[\d.]*)+\s*")


def _hollow(match: re.Match[str]) -> str:
    """A bracket kept with its inside blanked, unless an operator joins it to a number or it
    holds a sum alone ("(25 + 475) µL")."""
    tail = match.string[match.end():match.end() + 3].lstrip()
    if tail[:1] in ("*", "×", "÷", "/", "+") or _SUM.fullmatch(match.group(1)):
        return match.group(0)
    return "(" + " " * len(match.group(1)) + ")"
