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
    if "=" not in text:
        return False
    masked = _mask_parens(text)
    if "=" not in masked or is_base_verb_start(text.lstrip("-•*> \t")):
        return False  # "wash x5 (more washes = less background)": a remark in brackets
    # "position 2 = blank", "S0 = 0 ng/mL" name things; a calculation computes
    # ("S0 = 0 ng/mL, S1 = 1 ng/mL" is a list of names; "A = B × C = D" is a chain)
    return bool(re.search(r"=[^=,;]*=", masked) or _ARITHMETIC.search(text)
                or _DEFINITION.search(masked))
