"""Verbs misspelled by one letter ("Dispence", "Incubte", "Aspriate"): the words the reader
accepts one edit away from, and the words it never takes for them ("plates", "sample")."""

from __future__ import annotations

_FUZZY_TARGETS = ("dispense", "pipette", "incubate", "aspirate", "transfer", "measure",
                  "remove", "decant", "discard", "shake", "rinse", "dilute", "prepare",
                  "reconstitute", "incubation", "absorbance")
_FUZZY_DENY = frozenset({"plates", "plated", "planes", "blanks", "blacks", "waters", "washer",
                         "washers", "reader", "readers", "places", "sample", "simple",
                         "ample", "samples", "shaker", "shakers", "remote", "measures",
                         "distance", "dispenser", "pipettes", "pipettor", "incubator"})


def _damerau1(a: str, b: str) -> bool:
    """True when ``a`` and ``b`` differ by one edit (insert, delete, swap, transpose)."""
    if a == b or abs(len(a) - len(b)) > 1:
        return a == b
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        return len(diff) == 1 or (len(diff) == 2 and diff[1] == diff[0] + 1
                                  and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]])
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    return any(long_[:i] + long_[i + 1:] == short for i in range(len(long_)))


def one_edit_verb(word: str) -> str | None:
    """The verb (or step noun) ``word`` misspells by one letter ("Dispence" -> dispense,
    "Incubte" -> incubate), for words of 6+ letters; None for any other word."""
    low = word.lower()
    if len(low) < 6 or low in _FUZZY_DENY or not low.isalpha():
        return None
    for target in _FUZZY_TARGETS:
        if target[0] == low[0] and abs(len(target) - len(low)) <= 1 and _damerau1(low, target):
            return target
    return None
