"""Layout coverage: every used well gets what the protocol says its role gets, once.

Read from the simulator's well ledgers (what really reached each well) and the
layout's roles:

* ``layout.no_sample`` (error): a used standard, sample, blank or control well never
  receives its own liquid (the standard curve or a sample would be missing);
* ``layout.one_for_many`` (warning): where the family adds no samples (cells in the
  wells), wells whose layout liquids differ (six compounds at nine concentrations) all get
  one reservoir liquid named as varying per well ("compound dilutions") and none gets its
  own: the run is not the plate the layout plans;
* ``layout.twice`` (error): a well receives its own liquid from two steps, or the
  liquid of another layout well (QC wells filled twice, standards mixed up);
* ``layout.excluded`` (error): a step whose sentence excludes a group ("excluding the
  NSB wells", "except the blanks") reaches wells of that group;
* ``layout.only`` (error): a step "to the B0 wells only" reaches other wells;
* ``layout.dilution_level`` (error): an in-plate serial dilution leaves a calibrant well at
  another concentration than the layout's (:mod:`plateflow.validate.dilution_check`; the
  wells such a chain fills and a diluent-only blank count as receiving their own liquid);
* ``layout.destination``: a step whose sentence names some wells reaches every well
  (:mod:`plateflow.validate.destination_check`).

A default layout (the user gave none) is not checked: its wells have no roles.
"""

from __future__ import annotations

import re
from functools import cache
from typing import Any

from plateflow.model.layout import SAMPLE_LIKE_ROLES, PlateLayout, WellRole
from plateflow.model.protocol import DispenseStep, StructuredProtocol
from plateflow.model.selection import names_wells
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.simulate.result import SimulationResult
from plateflow.validate.destination_check import check_destinations
from plateflow.validate.dilution_check import dilution_series
from plateflow.validate.findings import Finding, Location

# Words that name a role's wells in an exclusion ("except the standard wells").
ROLE_WORDS: dict[str, WellRole] = {
    "blank": WellRole.BLANK, "standard": WellRole.CALIBRANT, "calibrant": WellRole.CALIBRANT,
    "calibrator": WellRole.CALIBRANT, "sample": WellRole.SAMPLE, "control": WellRole.CONTROL,
}
_EXCLUDE = re_compile(
    r"\b(?:except(?:\s+for)?|excluding|exclude|but\s+not(?:\s+(?:to|in))?|other\s+than|"
    r"not\s+(?:to|in|into))\s+(?:the\s+|any\s+)?([\w-]+(?:\s+and\s+[\w-]+)?)", re.I)
_ONLY = re_compile(r"\b(?:to|in|into)\s+(?:the\s+)?([\w-]+)\s+wells?\s+only\b|"
                   r"\bonly\s+(?:to|in|into)\s+(?:the\s+)?([\w-]+)\s+wells?\b", re.I)


def _group(layout: PlateLayout, word: str) -> list[str]:
    """The wells a word names: a role ("blank") or a named subgroup ("NSB", "B0")."""
    key = word.lower().rstrip("s")
    if key in ROLE_WORDS:
        return layout.wells_with_role(ROLE_WORDS[key])
    grouped = layout.group(word) or layout.group(key)  # a named group of the layout
    if grouped:
        return grouped
    named = [w.well for w in layout.wells
             if w.sample and w.sample.lower().rstrip("s") == key]
    return named


def _groups(layout: PlateLayout, phrase: str) -> list[str]:
    wells: list[str] = []
    for word in re.split(r"\s+and\s+", phrase):
        wells += _group(layout, word)
    return wells


SAMPLE_WORDS = ("standard", "sample", "calibra", "control", "specimen", "serum", "plasma",
                "lysate", "unknown", "blank")
PER_WELL_WORDS = ("compound", "dilutions", "treatment", "drug", "inhibitor", "titration",
                  "test article", "test substance", "dose", "doses")
"""Words of a liquid that differs from well to well ("the compound dilutions", "treatment
medium"): one reservoir of it cannot be what a layout of different liquids plans.  An
assay reagent ("4% formaldehyde", "ATP detection reagent") is the same in every well."""


_NOTHING_OF_ITS_OWN = re_compile(r"\b(?:no|without|w/o)\s+\w+|\b(?:buffer|diluent)\s+only\b",
                                 re.I)
"""A control the layout names by what it lacks ("control no serum", "diluent only")."""


@cache
def _sample_like(liquid: str) -> bool:
    """A reservoir liquid that is itself a sample ("plasma diluted 1:50")."""
    from plateflow.assays import mentions_any

    return mentions_any(liquid, SAMPLE_WORDS)


def _short(wells: list[str]) -> list[str]:
    return list(dict.fromkeys(wells))


def _named_additions(protocol: StructuredProtocol | None) -> set[int]:
    """The reservoir dispenses that name the wells they reach (model.selection.names_wells)."""
    if protocol is None:
        return set()
    return {i for i, s in enumerate(protocol.instrument) if isinstance(s, DispenseStep)
            and not s.from_layout and names_wells(s.target)}


def check_layout(layout: PlateLayout, protocol: StructuredProtocol | None,
                 simulation: SimulationResult, samples_added: bool = True,
                 text_names_samples: bool = True) -> list[Finding]:
    """The findings of the module doc (none for a default layout or a rejected run).

    ``samples_added``: the assay family pipettes standards and samples into the plate
    (ELISA, protein assays).  Otherwise (cells already in the wells, plain dispensing) a
    well without its own liquid is a finding only when the run has a layout dispense.
    """
    if layout.is_default or not simulation.ok:
        return []
    layout_dispense = protocol is not None and any(
        getattr(s, "from_layout", False) for s in protocol.instrument)
    # The family adds samples, and the text speaks of them (a plain dye dispense on a
    # layout with sample wells adds none); or the run itself has a layout dispense.
    samples_added = layout_dispense or (samples_added and text_names_samples)
    findings: list[Finding] = []
    own_liquid = {w.well: w.liquid() for w in layout.wells if w.role in SAMPLE_LIKE_ROLES}
    layout_liquids = set(own_liquid.values())
    missing: list[str] = []
    standing_in: dict[str, dict[str, str]] = {}  # sample-like trough liquid -> well -> own
    twice: list[str] = []
    foreign: list[str] = []
    series = dilution_series(layout, protocol, simulation)  # wells a serial chain fills
    named_steps = _named_additions(protocol)
    for well, liquid in own_liquid.items():
        if well in series.calibrant_wells:
            continue  # its calibrant came by the in-plate dilution: checked by its level
        ledger = simulation.wells.get(well)
        adds = [e for e in (ledger.entries if ledger else []) if e.kind == "add"]
        # The questions below are about which liquids came, not how often: asked of the
        # few distinct ones (a 1536-well plan adds ~16 times to each of its wells).
        came = {e.liquid for e in adds}
        other = any(got in layout_liquids and got != liquid for got in came)
        if (liquid == "blank" or _NOTHING_OF_ITS_OWN.search(liquid)) and series.diluents and \
                not other and not came.isdisjoint(series.diluents):
            continue  # "Row H is the blank (diluent only)", a "no serum" control: the
            # liquid that diluted the series is all such a well holds
        steps = {e.step for e in adds if e.liquid == liquid}
        stand_in = next((got for got in sorted(came) if _sample_like(got)), None) \
            if not steps else None
        if stand_in is not None:
            standing_in.setdefault(stand_in, {})[well] = liquid
        if not steps and stand_in is None and not (
                layout.get(well).role in (WellRole.BLANK, WellRole.CONTROL)
                and any(e.step in named_steps for e in adds)):
            # (a blank or control filled by a reservoir step that names it, "assay buffer
            # into the NSB and B0 wells", has that liquid for its own)
            missing.append(well)
        elif len(steps) > 1:
            twice.append(well)
        if other:
            foreign.append(well)
    if missing and samples_added:
        findings.append(Finding(
            criterion="completeness", check="layout.no_sample", source="layout",
            location=Location(wells=missing),
            message=f"{len(missing)} standard/sample/blank/control well(s) never receive "
                    "their own liquid",
            fix="add the instruction that puts standards and samples in their wells (e.g. "
                "'Add 100 µL of standard or sample to each well'), check its spelling, or mark "
                "these wells empty in the layout"))
    if missing and not samples_added:
        findings += _one_for_many(missing, own_liquid, simulation)
    findings += _one_trough_for_samples(standing_in)
    if twice:
        findings.append(Finding(
            criterion="completeness", check="layout.twice", source="layout",
            location=Location(wells=twice),
            message=f"{len(twice)} well(s) receive their standard/sample in two steps",
            fix="keep one addition of the standards and samples in the text, or aim the second "
                "one at other wells"))
    if foreign:
        findings.append(Finding(
            criterion="completeness", check="layout.twice", source="layout",
            location=Location(wells=foreign),
            message=f"{len(foreign)} well(s) receive the standard/sample meant for other wells",
            fix="aim each addition at its own group of wells in the text (e.g. 'to the "
                "standard wells'), or correct the layout"))
    findings += series.findings
    if protocol is not None:
        findings += _exclusions(layout, protocol, simulation)
        flagged = frozenset(f.location.step for f in findings
                            if f.check in ("layout.excluded", "layout.only"))
        findings += check_destinations(layout, protocol, simulation, flagged)
    return findings


def _one_trough_for_samples(standing_in: dict[str, dict[str, str]]) -> list[Finding]:
    """A sample-like liquid from one trough ("serum", "diluted plasma") stands for the
    layout's own liquid of a well only while those wells share one: eight sera in eight rows,
    or a serum at ten dilutions, are not one trough."""
    findings = []
    for trough, wells in standing_in.items():
        own = set(wells.values())
        if len(own) < 2:
            continue
        findings.append(Finding(
            criterion="completeness", check="layout.one_for_many", source="layout",
            location=Location(wells=list(wells)),
            message=f"{len(wells)} well(s) whose layout gives {len(own)} different samples "
                    f"all get '{trough}' from one reservoir",
            fix="say that each well takes its own sample from the layout (e.g. 'add 100 µL of "
                "each serum to its wells', 'per plate map'), or give those wells one sample "
                "in the layout"))
    return findings


def _one_for_many(missing: list[str], own_liquid: dict[str, str],
                  simulation: SimulationResult) -> list[Finding]:
    """Wells with different layout liquids that all get one and the same other liquid."""
    liquids = {own_liquid[w] for w in missing}
    if len(liquids) < 2:
        return []  # one layout liquid (a plain dye plate): nothing says the wells differ
    shared: dict[str, int] | None = None  # liquid -> the first command that added it
    for well in missing:
        ledger = simulation.wells.get(well)
        got: dict[str, int] = {}
        for e in ledger.entries if ledger else []:
            if e.kind == "add" and e.index >= 0:  # not what the plate held at the start
                got.setdefault(e.liquid, e.index)
        shared = got if shared is None else {k: min(v, got[k]) for k, v in shared.items()
                                             if k in got}
    if not shared:
        return []
    from plateflow.assays import mentions_any

    stems = _varied_stems(liquids)
    per_well = [k for k in shared if mentions_any(k, PER_WELL_WORDS)
                or stems & set(re.findall(r"[\w.-]+", k.lower()))]
    if not per_well:
        return []  # an assay reagent for every well; the layout's liquids came before the run
    liquid = min(per_well, key=shared.__getitem__)
    return [Finding(
        criterion="completeness", check="layout.one_for_many", source="layout",
        location=Location(wells=missing), severity="warning",
        message=f"{len(missing)} well(s) whose layout gives {len(liquids)} different liquids "
                f"all get '{liquid}' from one reservoir, and none gets its own",
        fix="say that each well takes its own liquid from the layout (e.g. 'add 100 µL of "
            "the compound dilutions per plate map'), or give those wells one liquid in the "
            "layout")]


def _varied_stems(liquids: set[str]) -> set[str]:
    """The names the layout gives in several versions: "7b" of "sample 7b_0.1uM", "sample
    7b_0.3uM" ...  A reservoir liquid named with one ("fresh medium containing 7b") is that
    compound in one version for every well, where the layout plans each well its own."""
    counts: dict[str, int] = {}
    for liquid in liquids:
        words = re.split(r"[\s_]+", liquid.lower().strip())
        if len(words) >= 2 and words[0] in ("sample", "control", "calibrant"):
            counts[words[1]] = counts.get(words[1], 0) + 1
    return {stem for stem, n in counts.items() if n >= 2 and re.search(r"[a-z]", stem)
            and len(stem) >= 2}


def _reached(simulation: SimulationResult, step: int) -> list[str]:
    return [well for well, ledger in simulation.wells.items()
            if any(e.kind == "add" and e.step == step for e in ledger.entries)]


def _exclusions(layout: PlateLayout, protocol: StructuredProtocol,
                simulation: SimulationResult) -> list[Finding]:
    out: list[Finding] = []
    order = layout.plate.order()
    for index, step in enumerate(protocol.instrument):
        span: Any = step.span
        if span is None or step.op not in ("dispense", "transfer"):
            continue
        if not (_EXCLUDE.search(span.text) or _ONLY.search(span.text)):
            continue  # most steps: no ledger walk
        reached = set(_reached(simulation, index))
        excluded: list[str] = []
        for match in _EXCLUDE.finditer(span.text):
            excluded += [w for w in _groups(layout, match.group(1)) if w in reached]
        if excluded:
            wells = sorted(_short(excluded), key=order.__getitem__)
            out.append(Finding(
                criterion="completeness", check="layout.excluded", source="layout",
                location=Location(step=index, line=span.line, wells=wells),
                message=f"step [{index + 1}] ({step.op}) reaches wells its sentence excludes",
                fix="the exclusion was not applied: name the wells the addition goes to "
                    "instead (e.g. 'to the standard and sample wells'), and check that the "
                    "excluded wells have their role or name in the layout"))
        for match in _ONLY.finditer(span.text):
            group = set(_groups(layout, match.group(1) or match.group(2)))
            if not group:
                continue
            outside = sorted(reached - group, key=order.__getitem__)
            if outside:
                out.append(Finding(
                    criterion="completeness", check="layout.only", source="layout",
                    location=Location(step=index, line=span.line, wells=outside),
                    message=f"step [{index + 1}] ({step.op}) is meant for the "
                            f"{match.group(1) or match.group(2)} wells only but reaches others",
                    fix="give those wells their role (or subgroup name) in the layout"))
    return out
