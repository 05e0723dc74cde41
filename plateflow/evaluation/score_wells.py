"""Wells in the benchmark score (FORMAT.md v1.1): well names and written ranges as sets.

A ``wells`` value names wells one by one ("A01", "B2") or as written ranges ("B2-G11": the
rectangle of rows B-G by columns 2-11); two values are the same when they name the same set
of wells.  Normalization's rule 6 merges the wells of two steps it joins.
"""

from __future__ import annotations

from typing import Any

from plateflow.regex_cache import compile as re_compile  # kept on disk


def stated(step: dict[str, Any], param: str) -> bool:
    """True when ``step`` gives ``param`` a value."""
    return param in step and step[param] is not None


_WELL_NAME = re_compile(r"\s*([A-Za-z]{1,2})0*(\d{1,2})\s*")
_WELL_SPAN = re_compile(r"\s*([A-Za-z])0*(\d{1,2})\s*[-–:]\s*([A-Za-z])0*(\d{1,2})\s*")


def well_set(value: Any) -> frozenset[str] | None:
    """The wells a ``wells`` value names, as canonical names ("A01" -> "A1"); None if unreadable.

    Elements are well names or written ranges ("B2-G11": rows B-G x columns 2-11).
    """
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list):
        return None
    wells: set[str] = set()
    for item in value:
        if not isinstance(item, str):
            return None
        span = _WELL_SPAN.fullmatch(item)
        if span:
            r1, r2 = sorted((span.group(1).upper(), span.group(3).upper()))
            c1, c2 = sorted((int(span.group(2)), int(span.group(4))))
            wells.update(f"{chr(r)}{c}" for r in range(ord(r1), ord(r2) + 1)
                         for c in range(c1, c2 + 1))
            continue
        name = _WELL_NAME.fullmatch(item)
        if not name:
            return None
        wells.add(f"{name.group(1).upper()}{int(name.group(2))}")
    return frozenset(wells)


def _union_wells(a: Any, b: Any) -> list[str] | None:
    """Rule 6: the wells of a merged step (unstated on both sides stays unstated)."""
    if a is None and b is None:
        return None
    left, right = well_set(a) or frozenset(), well_set(b) or frozenset()
    return sorted(left | right, key=lambda w: (w[0], int(w[1:])) if w[1:].isdigit() else (w, 0))


def _same_wells(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """Rule 4's condition on wells: equal, or not stated on one side."""
    if not stated(a, "wells") or not stated(b, "wells"):
        return True
    return well_set(a["wells"]) == well_set(b["wells"])


def _merge_wells(last: dict[str, Any], step: dict[str, Any]) -> None:
    """Rule 6: ``last`` absorbs ``step``; its wells become the union of both."""
    wells = _union_wells(last.get("wells"), step.get("wells"))
    if wells is not None:
        last["wells"] = wells
