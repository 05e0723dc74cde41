"""Builders: one clause of a given operation -> one typed instrument step.

Each builder reads the quantities of its clause (via :mod:`plateflow.parse.quantities`)
and fills the shared step model; what the text does not state stays unset and gets
a warning, so nothing is invented.  Deciding *which* builder applies is the job of
:mod:`plateflow.parse.sentence_reader`.

The wait builders (incubate, shake) are in :mod:`plateflow.parse.wait_steps` and the read
builder in :mod:`plateflow.parse.read_steps`; they are importable from here as before.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import (
    DispenseStep,
    RemoveStep,
    TransferStep,
    WashStep,
)
from plateflow.model.quantities import Range, resolve
from plateflow.model.selection import WellSelection
from plateflow.parse.additions import EVERY_WELL as _EVERY_WELL
from plateflow.parse.additions import addition_target, role_addition, without_top_up
from plateflow.parse.excluded_wells import aimed_wells
from plateflow.parse.group_targets import (
    Chosen,
    chosen_name,
    each_sample_container,
    group_selection,
    layout_named,
    named_groups,
    role_list_bracket,
)
from plateflow.parse.labware import is_labware
from plateflow.parse.lazy import lazy_re
from plateflow.parse.per_layout import per_designated_wells, per_map
from plateflow.parse.quantities import (
    Found,
    find_repeats,
    find_volumes,
)
from plateflow.parse.read_steps import build_read, read_mode
from plateflow.parse.reagents import (
    clean_phrase,
    group_noun,
    is_assay_reagent,
    is_reagent_phrase,
    sample_like_target,
)
from plateflow.parse.soak import find_soak, strip_soak
from plateflow.parse.wait_steps import DARK, NOT_DARK, SHAKING, build_incubate, build_shake
from plateflow.parse.wells import GRIDS, Grid, line_wells, without_order

__all__ = ["DARK", "NOT_DARK", "SHAKING", "build_dispense", "build_incubate", "build_read",
           "build_remove", "build_shake", "build_transfer", "build_wash", "extend_serial",
           "line_wells", "read_mode", "shift_wells", "wash_reagent"]

WELL_VOLUME_LIMIT_UL = 1000.0
"""Volumes above this cannot be per-well volumes of a microplate (they are per plate/tube)."""


_PARENS = lazy_re(r"\([^()]*\)")


def _aimed_lines(where: str, grid) -> list[str]:
    """The wells ``where`` names.  Wells in a parenthesis after the wells themselves may say
    what goes where ("columns 1 to 10 of rows A-D (dilution 1 in column 1 ... dilution 10 in
    column 10)", "column 1 (A1 -> A1 and B1, A2..A6 -> C1..H1)"): wells that lie outside the
    named ones are no more wells; wells within them narrow them ("row A (A1-A3)")."""
    wells = line_wells(where, grid)
    if "(" not in where:
        return wells
    named = line_wells(_PARENS.sub(" ", where), grid)
    return named if named and not set(wells) <= set(named) else wells


_PER_WELL_WORDS = lazy_re(r"/\s*well\b|\bper\s+well\b|\beach\s+well\b", re.I)


def _volume(clause: str, hits: list[Found] | None = None) -> Found | None:
    """The per-well volume of a clause: one marked per well first, else the first plausible."""
    hits = find_volumes(clause) if hits is None else hits
    plausible = [h for h in hits if h.per != "other" and (resolve(h.value) or 0)
                 <= WELL_VOLUME_LIMIT_UL]
    per_well = [h for h in plausible if h.per == "well"]
    if per_well:
        return per_well[0]
    if plausible and _PER_WELL_WORDS.search(clause):
        return plausible[0]
    if plausible:
        return plausible[0]
    if re.search(r"/\s*well\b|\bper\s+well\b|\b(?:each|every)\s+well\b", clause, re.I):
        # a per-well volume no well holds ("add 5000 µL to each well") is kept, so that the
        # compiler refuses it naming the volume, instead of "no volume is given"
        return next((h for h in hits if h.per != "other"), None)
    return None


def _volume_warnings(hit: Found | None, hits: list[Found], what: str) -> list[str]:
    warnings = []
    if hit and hit.alternatives:
        shown = " or ".join(f"{a:g}" for a in hit.alternatives)
        warnings.append(f"{what}: the text gives alternatives ({shown} µL); using "
                        f"{hit.alternatives[0]:g} µL")
    values = {resolve(h.value) for h in hits if h.per != "other"}
    if hit and len(values) > 1:
        warnings.append(f"{what}: several volumes in one sentence; using {hit.text}")
    return warnings


_FORMAT_SAMPLE_WORDS = lazy_re(
    r"standard|sample|calibra|blank|control|specimen|unknown", re.I)
_EACH_LIQUID = lazy_re(r"\b(?:each|every|individual)\s+(?:[\w:/.-]+\s+){0,2}?[a-z]+", re.I)
_NOT_TO = lazy_re(r"\b(?:but\s+)?not\s+(?:to|into|in|onto)\b", re.I)


def _negated(clause: str, destination: str) -> str:
    """"100 µL per well (B2-G11), NOT to the PBS outer wells": the phrase after "not to" is
    the wells left out, the wells before it the destination, read as "B2-G11 except the
    outer wells" (read alone, the destination was the outer wells, exactly the wrong ones)."""
    negated = _NOT_TO.search(clause)
    head = destination.split(".")[0].strip()  # (the reader may append " per well")
    if negated is None or not head or head not in clause[negated.end():]:
        return destination
    return f"{clause[:negated.start()]} except {clause[negated.end():]}"


def build_dispense(clause: str, reagent: str, destination: str, subject: str = "",
                   grid: Grid = GRIDS[96]) -> DispenseStep:
    """Add a liquid: reagent phrase, per-well volume, layout group or reservoir reagent;
    wells named by rows or columns on ``grid``, the plate the text names."""
    hits = find_volumes(clause)
    hit = _volume(clause, hits)
    warnings = []
    if not reagent:
        reagent = subject
    name = reagent or "unnamed reagent"
    if not reagent:
        warnings.append("the reagent is not named; check which liquid this step adds")
    warnings += _volume_warnings(hit, hits, f"dispense of {name}")
    if hit is None:
        warnings.append(f"no volume stated for {name}: give the volume per well")
    target = sample_like_target(reagent, destination)
    liquid_part = clause[:clause.find(destination)] if destination and destination in clause \
        else clause  # ("... to every lysate and blank well": the wells, not the liquid)
    if target is None and (each := _EACH_LIQUID.search(liquid_part)) is not None:
        target = sample_like_target(each.group(0))  # "each serum (1:100)": one per well/row
    if target is None and each_sample_container(liquid_part):
        target = "sample_like"  # "200 µL of each cooled tube": a reaction made off the plate
    if target is None and reagent and (roles := role_list_bracket(clause, reagent)):
        target = sample_like_target(roles)  # "... from the strips (standards, blanks, samples)"
    added = addition_target(reagent, destination, clause) if target else None
    if added is not None:  # "matrix solution to the standard and control wells": a buffer
        target, name = None, without_top_up(name)  # ("additional buffer": the buffer)
    if target and reagent and not _FORMAT_SAMPLE_WORDS.search(reagent):
        # "20 µL assay buffer to the blank wells", "QC1": say which layout liquid it is
        name = f"{name} ({group_noun(target)})"
    aimed = aimed_wells(without_order(_negated(clause, destination)), grid) \
        if destination else None
    left_out = aimed if isinstance(aimed, WellSelection) else None  # "every well except A1"
    wells = aimed if isinstance(aimed, list) else [] if left_out else \
        _aimed_lines(without_order(destination), grid)
    if target is None and added is None and not wells and not left_out and destination:
        added = role_addition(reagent, destination)  # "conjugate to the standard wells only"
    chosen = None if wells or added is not None or left_out else named_groups(
        reagent, destination, target is not None, sample_like_target(reagent) is not None)
    if added is not None and not wells:
        # "lysis buffer to the maximum-release control wells": an addition to that group
        group = group_selection(destination)
        if isinstance(group, WellSelection) and group.fallback:
            chosen = Chosen(group, False)
    if chosen is not None and chosen.selection.fallback and not chosen.from_layout and reagent:
        name = reagent  # an addition to a group ("lysis buffer"), not that group's own liquid
    if chosen is not None:  # "into the NSB wells", "to every well except the B0 wells"
        name = chosen_name(reagent, name, chosen)
    if target is None and added is None and chosen is None and not wells and not left_out \
            and destination and not _EVERY_WELL.search(destination):
        added = layout_named(destination)  # "to the LPS wells": the layout's, never all
    step = DispenseStep(
        reagent=name, volume_ul=hit.value if hit else None,
        target=left_out or (chosen.selection if chosen else (wells or target or added or "all")),
        from_layout=chosen.from_layout if chosen else target is not None,
        warnings=warnings,
    )
    if not step.from_layout and (per_map(clause) or (
            per_designated_wells(destination or clause) and not is_assay_reagent(reagent))):
        # "100 µL compound dilutions to B2-G11 per map": each well's own liquid, no trough
        step.from_layout = True
        if step.target == "all" and not wells:
            step.target = "sample_like"
    return step


def shift_wells(wells: list[str], rows: int, columns: int) -> list[str] | None:
    """The wells moved by a row/column offset, or None when one leaves a 384-well plate."""
    moved = []
    for well in wells:
        row, column = ord(well[0]) - ord("A") + rows, int(well[1:]) + columns
        if not (0 <= row < 16 and 1 <= column <= 24):
            return None
        moved.append(f"{chr(ord('A') + row)}{column}")
    return moved


def extend_serial(step: TransferStep, times: int) -> bool:
    """Continue a serial dilution ``times`` more steps along its own direction.

    "transfer 100 µL from A1/A2 to B1/B2 ... continue this procedure 5 times" adds
    B->C ... F->G: every new source is the previous target, so the compiler runs the
    pairs in order as a chain.  Returns False when the direction is unclear.
    """
    if not step.sources or len(step.sources) != len(step.targets) or times <= 0:
        return False
    width = len(step.sources) if len(step.sources) == len(step.targets) else 0
    first, target = step.sources[0], step.targets[0]
    rows, columns = ord(target[0]) - ord(first[0]), int(target[1:]) - int(first[1:])
    if (rows, columns) == (0, 0) or not all(
            ord(t[0]) - ord(s_[0]) == rows and int(t[1:]) - int(s_[1:]) == columns
            for s_, t in zip(step.sources, step.targets, strict=True)):
        return False
    last = step.targets[-width:]
    for _ in range(times):
        moved = shift_wells(last, rows, columns)
        if moved is None:
            return False
        step.sources += last
        step.targets += moved
        last = moved
    return True


def build_transfer(clause: str, reagent: str, context: str = "",
                   grid: Grid = GRIDS[96]) -> TransferStep:
    """Move liquid between wells of the plate: ``from A1-A12 to B1-B12``.

    Without a "from", the wells the sentence named before (``context``, e.g. "mix the
    contents of wells A1 and A2 ... and transfer 100 µL to wells B1 and B2") are the
    sources; "column 1"/"row B" name whole lines of the text's plate (``grid``: on a
    384-well plate column 1 is A1-P1).
    """
    hit = _volume(clause)
    source = re.search(r"\bfrom\b(.*?)(?:\bto\b|\binto\b|$)", clause, re.I)
    target = re.search(r"\b(?:to|into)\b(.*)$", clause, re.I)
    sources = line_wells(source.group(1), grid) if source else []
    targets = line_wells(target.group(1), grid) if target else []
    if not sources and context:
        sources = line_wells(context, grid)
    if sources and targets and len(targets) == 1 and len(sources) > 1:
        targets = []  # one target for many sources is no pairwise list
    mix = re.search(r"\bmix(?:ing)?\b[^.]*?(\d+)\s*(?:times|x\b|cycles)", clause, re.I)
    warnings = []
    if not sources or not targets or len(sources) != len(targets):
        warnings.append("the source and target wells of this transfer are not both listed "
                        "(write e.g. 'from A1-A12 to B1-B12')")
    if hit is None:
        warnings.append("no transfer volume stated")
    return TransferStep(reagent=reagent, volume_ul=hit.value if hit else None,
                        sources=sources, targets=targets,
                        mix_cycles=int(mix.group(1)) if mix else 0, warnings=warnings)


def build_remove(clause: str) -> RemoveStep:
    """Empty the wells (a volume only when the text takes out a stated amount)."""
    hit = _volume(clause) if re.search(r"\d", clause) else None
    return RemoveStep(volume_ul=hit.value if hit else None)


def wash_reagent(clause: str) -> str:
    """The wash liquid: ``with PBS/1% Tween``, ``with 300 µl of diluted Wash Buffer``."""
    found = _wash_reagent_after_preposition(clause)
    if found:
        return found
    # terse "wash x3 PBST 200ul" / "Wash 4 times, 300 µL PBST": the word left over
    rest = re.sub(r"^\s*\S+", "", clause)
    for hit in sorted(find_repeats(rest) + find_volumes(rest), key=lambda h: -h.start):
        rest = rest[:hit.start] + " " + rest[hit.end:]
    words = [w.rstrip(".,;:") for w in re.findall(r"[A-Za-z][\w/+%.-]*",
                                                   re.sub(r"\(.*?\)", " ", rest))]
    words = [w for w in words if w and w.lower() not in _WASH_FILLER]
    liquid = [w for w in words if w.lower() not in _LIQUID_CONDITIONS]
    if 1 <= len(words) <= 3 and liquid and all(_WASH_LIQUID_WORD.search(w) and not re.search(
            r"wash|aspirat", w, re.I) for w in liquid):
        return " ".join(words)  # "wash 1x 150 uL warm PBS": the liquid with its condition
    return ""


_LIQUID_CONDITIONS = frozenset({
    "warm", "warmed", "pre-warmed", "prewarmed", "cold", "ice-cold", "chilled", "cool",
    "fresh", "sterile", "filtered", "diluted", "1x",
})
"""Words that say how a wash liquid is kept, before its name ("warm PBS", "ice-cold TBS"):
part of the liquid's name, as a person loading the trough must read it."""


_WASH_LIQUID_WORD = lazy_re(
    r"^[A-Z]{2,}[A-Za-z0-9/+-]*$|(?i:buffer|pbs|tbs|water|saline|tween|h2o)")
"""A word that can name a wash liquid on its own: an acronym (PBST, TBS-T) or a liquid noun."""


_WASH_FILLER = frozenset({
    "the", "plate", "plates", "wells", "well", "all", "each", "every", "times", "time", "per",
    "and", "then", "again", "as", "before", "above", "in", "step", "x", "with", "of",
    "microplate", "strips", "twice", "once", "thrice", "more", "total", "a", "cycles", "used",
    "cycle", "for", "microwell", "microwells", "strip", "microtiter", "microtitre", "by",
    "using", "repeat", "repeating", "process", "procedure", "but",
    "thoroughly", "gently", "carefully", "manually", "automatically",
})


_DOCUMENT_PART = lazy_re(r"\b(?:section|chapter|instructions?|manual|insert|page|appendix|"
                            r"protocol|datasheet)\s*\d*\s*$", re.I)
""""... as listed in the Plate Washing section": a part of the document, not a liquid."""


# (compiled once, with their first characters: they run on every wash clause)
_WASH_LIQUID_AFTER = lazy_re(r"\b(?:with|using|in|by\s+adding)\s+(.+)$", re.I)
_PREVIOUS_WAY = lazy_re(r"(?:step|section|the\s+previous|previous|above|before|as\s+|(?:the\s+)?"
                        r"(?:usual|same|normal|standard|customary)\s+(?:way|manner|fashion)\b)",
                        re.I)
_WASH_DEVICE = lazy_re(r"(?:a|an|the)?\s*(?:microplate\s+|plate\s+|automatic\s+|"
                       r"automated\s+)?(?:washer|wash\s+bottle|multichannel|"
                       r"pipette|manifold|squirt)", re.I)
_WASH_STATION = lazy_re(r"\b(?:washer|washing\s+station|station|program|machine)\b", re.I)


def _wash_reagent_after_preposition(clause: str) -> str:
    match = _WASH_LIQUID_AFTER.search(clause)
    while match:
        tail = match.group(1)
        for hit in reversed(find_repeats(tail)):
            tail = tail[:hit.start] + " " + tail[hit.end:]
        phrase = clean_phrase(tail)
        phrase = re.sub(r"\s*\((?:\d+\s*/\s*\d+)\)\s*$", "", phrase)
        if _PREVIOUS_WAY.match(phrase):
            phrase = ""
        device = _WASH_DEVICE.match(phrase)
        wells = re.fullmatch(r"(?:each|every|all)?\s*(?:wells?|plates?)", phrase, re.I)
        station = _WASH_STATION.search(phrase) or _DOCUMENT_PART.search(phrase)
        if phrase and not device and not wells and not station and not is_labware(phrase) \
                and is_reagent_phrase(phrase):  # ("with the left pipette": the instrument)
            return phrase
        match = _WASH_LIQUID_AFTER.search(match.group(1)[1:])
    return ""


_COUNT_BEFORE_LIQUID = lazy_re(
    r"^\s*(?:then\s+)?(?:wash|rins)\w*\s+(?:(?:the\s+)?(?:plates?|wells)\s+)?(?P<n>\d{1,2})\s*[x×]\s+"
    r"(?=[A-Za-z])", re.I)
"""A count right after the wash verb, before the liquid: "washed 3x PBS-T" (after a preposition,
"with 1x PBS" is the liquid's strength)."""


_WASH_INTRO = lazy_re(r"\s*,?\s*(?:(?:each\s+time\s+)?as\s+follows|in\s+the\s+following\s+"
                      r"(?:way|manner)|as\s+below)\b", re.I)
"""The words that introduce a wash's spelled-out cycle: no liquid ("... in the following way:")."""


_AS_BEFORE = lazy_re(r"\b(?:as\s+before|again|as\s+above|similarly|as\s+described|"
                     r"as\s+in\s+step|same\s+way|as\s+previously|"
                     r"as\s+(?:in|under|at)\s+(?:(?:point|item|section)\s*)?#?\d)\b", re.I)
"""A wash that says it is the one before ("as before", "again", "as in step 4")."""


def build_wash(clause: str) -> tuple[WashStep, dict]:
    """Wash ``repeats`` times; returns the step and how its count was written."""
    repeats = find_repeats(clause)
    info: dict = {}
    count: float | Range = 1.0
    warnings: list[str] = []
    by_role = {h.role: h for h in reversed(repeats)}
    if "total" in by_role:
        count = by_role["total"].value
    elif "unrolled" in by_role:
        hit = by_role["unrolled"]
        info["unrolled"] = (hit.extra, int(resolve(hit.value) or 1))
        count = 1.0
    elif "plain" in by_role:
        count = next(h for h in repeats if h.role == "plain").value
    elif "more" in by_role:
        info["more"] = int(resolve(by_role["more"].value) or 0)
        count = by_role["more"].value
    if not repeats:
        counted = _COUNT_BEFORE_LIQUID.match(clause)  # "wash x3 PBST", "washed 3x PBS-T"
        count = float(counted.group("n")) if counted and 0 < int(counted.group("n")) <= 20 \
            else count
    if isinstance(count, Range):
        warnings.append(f"the text gives {count.min:g} to {count.max:g} washes; using "
                        f"{count.min:g}")
    if _AS_BEFORE.search(clause) and not repeats:
        info["inherit"] = True
    volume = _volume(clause)
    reagent = wash_reagent(_WASH_INTRO.sub("", strip_soak(clause)))
    soak = find_soak(clause)
    step = WashStep(repeats=max(1, int(resolve(count) or 1)),
                    volume_ul=volume.value if volume else None,
                    reagent=reagent or "wash buffer", warnings=warnings,
                    soak_s=soak[0] if soak else None)
    info["named"] = bool(reagent)
    return step, info


