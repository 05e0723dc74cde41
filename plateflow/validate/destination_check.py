"""Destination check: a dispense whose sentence names some wells must not reach them all.

The safety net under the parser (offline rules or an LLM): when a step's source
sentence aims at a restricted destination ("into the NSB wells", "to wells B2-G11",
"to row B", "to every well except the B0 wells") and the compiled step reaches every
used well of the layout, the run is not what the text says:

* ``layout.destination`` (error): the phrase resolves to wells of the layout (a named
  group, its role fallback, explicit wells, rows or columns, or an exclusion) and the
  step reaches others too;
* ``layout.destination`` (warning): the phrase names a role ("to the sample wells") or
  a group the layout does not have ("the QC1 wells"): plateflow cannot tell which wells
  are meant, a person must look (or add a group column to the layout).

A default layout (no roles), a rejected simulation and a sentence that several steps
share ("... to the NSB wells and TMB to every well") are not checked.
"""

from __future__ import annotations

import re
from typing import Any

from plateflow.compile.group_targets import resolve_selection
from plateflow.errors import LayoutError
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import StructuredProtocol
from plateflow.model.selection import WellSelection
from plateflow.parse.group_targets import group_selection
from plateflow.parse.wells import GRIDS, line_wells
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.simulate.result import SimulationResult
from plateflow.validate.findings import Finding, Location

_EVERY = re_compile(r"\b(?:all|every|each)\s+(?:of\s+)?(?:the\s+)?(?:used\s+|other\s+)?wells?\b",
                    re.I)
_LINES = re_compile(r"\b(?:to|into|in|onto)\s+(?:the\s+)?(?:wells?\s+[A-P]\d{1,2}\b|"
                    r"rows?\s+[A-P]\b|columns?\s+\d{1,2}\b)[^.;]*", re.I)
_CODE = re_compile(r"\b(?:to|into|in)\s+(?:the\s+|each\s+)?(?P<name>[A-Z][A-Z0-9]*\d[A-Z0-9]*|"
                   r"[A-Z]{2,6})\s+wells?\b")
"""A group code the lexicon does not know ("the QC1 wells", "the HPC wells")."""


_LAYOUT_NAME = re_compile(r"\b(?:to|into|in|onto)\s+(?:the\s+|each\s+|all\s+)?(?:of\s+the\s+)?"
                          r"(?P<name>[\w-]+(?:\s+[\w-]+)?)\s+wells?\b", re.I)
"""'to the vehicle wells': a name the lexicon does not know, which the layout may have."""


_PLACE = re_compile(r"\b(?:wells?|rows?|columns?)\b", re.I)


def _layout_named(text: str, layout: PlateLayout) -> tuple[str, list[str]] | None:
    """The phrase and wells of "to the X wells" where X (its last word, or two) is a group
    or a sample name of the layout: the layout says which wells are meant."""
    for match in _LAYOUT_NAME.finditer(text):
        words = match.group("name").split()
        for name in (" ".join(words), words[-1]):
            try:  # the compiler's own reading of a name: a layout group, else a sample name
                wells = resolve_selection(layout, WellSelection(include=[name]))
            except LayoutError:
                continue
            return f"the {name} wells", wells
    return None


def _shared_spans(protocol: StructuredProtocol) -> set[tuple[int, int]]:
    seen: dict[tuple[int, int], int] = {}
    for step in protocol.instrument:
        if step.span is not None:
            key = (step.span.start, step.span.end)
            seen[key] = seen.get(key, 0) + 1
    return {key for key, count in seen.items() if count > 1}


def _named(text: str, layout: PlateLayout) -> tuple[str, list[str] | None, bool]:
    """(phrase, wells it names or None when unknown, whether only roles name them)."""
    lines = _LINES.search(text)
    if lines:
        # the rows and columns of the run's plate: "columns 3-24" of a 384-well layout is
        # 16 rows x 22 columns, not the 96-well reading's 8 x 10
        wells = [w for w in line_wells(lines.group(0), GRIDS[layout.plate.size])
                 if layout.get(w)]
        return " ".join(lines.group(0).split()), wells, False
    chosen = group_selection(text)
    if isinstance(chosen, str):
        chosen = WellSelection(include=[chosen], phrase=f"the {chosen} wells")
    if isinstance(chosen, WellSelection):
        if chosen.include and _EVERY.search(text[:text.lower().find(
                chosen.phrase.split()[0].lower())]):
            return "", None, True  # "to all wells, including the blank wells"
        roles_only = not chosen.exclude and all(
            n in ("standards", "samples", "blanks", "controls") for n in chosen.include)
        try:
            return chosen.phrase, resolve_selection(layout, chosen), roles_only
        except LayoutError:
            return chosen.phrase, None, roles_only
    code = _CODE.search(text)
    if code:
        return " ".join(code.group(0).split()[1:]), layout.group(code.group("name")), False
    named = _layout_named(text, layout)
    if named:
        return named[0], named[1], False
    return "", None, True


def _reached_by_step(simulation: SimulationResult) -> dict[int | None, set[str]]:
    """Step -> the wells it added liquid to, from one pass over every ledger (a 1536-well
    plan holds ~40,000 entries: one pass, not one per step)."""
    reached: dict[int | None, set[str]] = {}
    for well, ledger in simulation.wells.items():
        # each step once per well (a wash adds to a well at every cycle)
        for step in {entry.step for entry in ledger.entries if entry.kind == "add"}:
            wells = reached.get(step)
            if wells is None:
                wells = reached[step] = set()
            wells.add(well)
    return reached


def check_destinations(layout: PlateLayout, protocol: StructuredProtocol,
                       simulation: SimulationResult,
                       flagged: frozenset[int] = frozenset()) -> list[Finding]:
    """The findings of the module doc; ``flagged``: steps another layout check names."""
    if layout.is_default or not simulation.ok:
        return []
    used = set(layout.used_wells())
    shared = _shared_spans(protocol)
    order = layout.plate.order()
    out: list[Finding] = []
    by_step: dict[int | None, set[str]] | None = None  # built when a step needs it
    for index, step in enumerate(protocol.instrument):
        span: Any = step.span
        if step.op != "dispense" or span is None or index in flagged \
                or (span.start, span.end) in shared or not _PLACE.search(span.text):
            continue
        if by_step is None:
            by_step = _reached_by_step(simulation)
        reached = by_step.get(index, set())
        if not used or not used <= reached:
            continue  # the step does not reach every well: its own target was applied
        phrase, named, roles_only = _named(span.text, layout)
        if not phrase or (named is not None and set(named) >= used):
            continue
        where = Location(step=index, line=span.line, wells=sorted(
            (reached - set(named)) if named else reached, key=order.__getitem__))
        certain = named is not None and not roles_only
        out.append(Finding(
            criterion="completeness", check="layout.destination", source="layout",
            severity="error" if certain else "warning", location=where,
            message=f"step [{index + 1}] ({step.op}) reaches every used well of the layout, "
                    f"but its sentence names '{phrase}'"
                    + (f" ({len(named)} well(s))" if named else ""),
            fix="aim the step at the wells the sentence names (e.g. 'to the NSB wells'), and "
                "give those wells their role or a group column in the layout (CSV column "
                "'group')" if certain else
                "check which wells the sentence means: name them in the layout (CSV column "
                "'group', e.g. NSB, B0) or in the text (e.g. 'wells H1-H2')"))
    return out


__all__ = ["check_destinations"]
