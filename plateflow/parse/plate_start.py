"""Sentences that say what the plate holds before the run: a :class:`PlateStart`.

"Cells were seeded at 10,000/well the day before in 100 µL medium", "The plate already
contains HeLa cells in 100 µL DMEM per well", "Use the pre-coated plate", "Pipette 50 µL
of each sample into its wells by hand before starting the run": work a person did
before this run, which the run starts from.  The reader records it (``ctx.plate_start``)
and the plate counts as holding liquid from then on, so "remove the medium" is plate
work.  The words are in ``lexicon/plate_start.yaml``; other languages reach them through
``lexicon/languages_*.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.plate_start import PlateStart
from plateflow.model.quantities import resolve
from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.clauses import split_clauses
from plateflow.parse.gate import gated
from plateflow.parse.group_targets import group_selection
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_durations, find_volumes
from plateflow.parse.read_patterns import PLATE_RE
from plateflow.parse.verbs import ACTIONS, clause_verb
from plateflow.parse.vessels import is_vessel_work
from plateflow.parse.wells import GRIDS, Grid, line_wells

MAX_START_UL = 5000.0
"""A per-well volume above this is no well's content (a flask's, a reservoir's)."""


@cache
def _patterns() -> dict[str, re.Pattern[str]]:
    table = lexicon("plate_start.yaml")

    def words(key: str) -> re.Pattern[str]:
        words = phrase_alternation(str(p).lower() for p in table[key])
        return re_compile(rf"(?<![\w-])(?:{words})(?![\w-])", re.I)

    seed = phrase_alternation(str(p).lower() for p in table["seed_verbs"])
    arrives = phrase_alternation(str(p).lower() for p in table["arrives"])
    passive = phrase_alternation(str(p).lower() for p in table["past_passive"])
    labels = phrase_alternation(str(p).lower() for p in table["cell_labels"])
    states = phrase_alternation(str(p).lower() for p in table["cell_states"])
    return {
        "cells": words("cells"), "prior": words("prior"), "state": words("state_verbs"),
        "media": words("media"), "coated": words("coated"), "coated_past": words("coated_past"),
        "coated_present": words("coated_present"),
        "by_hand": words("by_hand"),
        # "arrives with 100 µL ...": the verb, then the volume the plate comes with
        "arrives": re_compile(rf"(?<![\w-])(?:{arrives})\s+with\s+(?:about\s+|~\s*)?\d", re.I),
        "before_run": words("before_run"),
        # "Cells: HeLa in a 96-well plate": the label that opens a materials-list line
        "labelled": re_compile(rf"^\W*(?:{labels})\s*:\s*\S", re.I),
        "owner": words("owner_states"),
        # "cells are in 100 µL medium per well": the cells, a state verb, then the volume
        "cells_in": re_compile(rf"\bcells?\b(?:\s+\w+){{0,2}}?\s+(?:{states})\s+"
                               r"(?:about\s+|~\s*)?\d", re.I),
        "seed": re_compile(rf"(?<![\w-])(?:{seed})(?![\w-])", re.I),
        # "were seeded", "have been plated", "had previously been grown": done already
        "passive": re_compile(rf"\b(?:{passive})\s+(?:\w+\s+){{0,2}}?(?:{seed})\b", re.I),
    }


_DATED_PAST = lazy_re(
    r"\b(?:seeded|plated|grown|coated|blocked)\s*(?:on\s+)?[:(]?\s*"
    r"(?:\d{4}-\d{1,2}-\d{1,2}|\d{1,2}[./]\d{1,2}[./]\d{2,4})\b", re.I)
"""A participle with its date ("SEEDED 2026-11-03", "plated on 3.11.26"): done on another day,
as a LIMS status or a notebook records it."""
_TIME_WORDS = lazy_re(r"\b(?:overnight|o/n|for\s+\d)", re.I)
"""A coating with its time ("overnight") is a step being told, not the plate's state."""
_CELLS_SEEDED = lazy_re(r"\bcells\s+(?:seeded|plated|grown|cultured)\b", re.I)
""""Cells grown overnight in the wells (100 µL each)": a state, said with a participle."""
_CELL_NAME = lazy_re(r"(?:(?P<name>[A-Za-z0-9][\w-]*)\s+)?(?P<cells>cells?)\b", re.I)
_NOT_A_NAME = frozenset({"the", "these", "those", "all", "each", "our", "of", "seeded",
                         "plated", "grown", "were", "are", "with", "in", "at", "and", "no"})
_FINITE_STATE = lazy_re(
    r"^\W*(?:the\s+|all\s+|each\s+|every\s+)?(?:wells?|plates?)\b[^.;:]{0,40}?"
    r"\b(?:contains?|holds?)\b", re.I)
"""The wells or the plate as the subject of a present state ("Wells B1-C12 hold cells")."""
_COATED_WITH = lazy_re(
    r"\b(?:pre-?\s?)?coated\s+(?:\w+\s+){0,2}?with\s+(?:\d[\d.,]*\s*\S+\s+(?:of\s+)?)?(?P<what>[^,;.()]+?)"
    r"(?=\s+(?:overnight|and|at|for|in|the|before|by|,|;|\.)|\s*[,;.(]|$)", re.I)
_COATED_NOUN = lazy_re(
    r"\bpre-?\s?coated\s+(?P<what>[\w-]+(?:\s+[\w-]+)?)\s+(?:strips?|(?:micro)?plates?|wells?)\b",
    re.I)
""""pre-coated anti-IL-8 strips": what the strips are coated with."""
_LIQUID_OF = lazy_re(
    r"(?:\b|(?<=\d))[µuμ]L(?:\s*/\s*well|\s+per\s+well|\s+each)?\s+(?:of\s+)?(?P<what>[^,;.()]+?)"
    r"(?=\s+(?:over|on|in|into|at|with|per|to|for|before|by|the\s+day)\b|\s*[,;.(]|$)", re.I)


def _cells(text: str) -> str:
    """``HeLa cells`` when the text names the cells, else ``cells``."""
    match = _CELL_NAME.search(text)
    if match is None:
        return "cells"
    name = match.group("name") or ""
    if name and name.lower() not in _NOT_A_NAME and re.search(r"[A-Z0-9]", name) and \
            not re.fullmatch(r"[\d.,]+", name):  # "20 000 cells/well": a count, no name
        return f"{name} cells"
    return "cells"


def _volume(text: str) -> float | None:
    for hit in find_volumes(text):
        value = resolve(hit.value)
        if hit.per != "other" and value is not None and 0 < value <= MAX_START_UL:
            return float(value)
    return None


def _target(text: str, grid: Grid):
    wells = line_wells(text, grid)
    if wells:
        return wells
    if re.search(r"\bwells\b", text, re.I):
        chosen = group_selection(text)
        if chosen is not None:
            return chosen
    return "all"


def read_start(text: str, grid: Grid = GRIDS[96]) -> PlateStart | None:
    """The plate start one clause states, or None (a pure function of the text)."""
    pat = _patterns()
    if is_vessel_work(text):
        return None  # "cells were grown in T75 flasks": bench work, not the plate
    plate = bool(PLATE_RE.search(text))
    prior = bool(pat["prior"].search(text)) or bool(_DATED_PAST.search(text))
    coated = pat["coated"].search(text) or (prior and pat["coated_past"].search(text)) or (
        pat["coated_present"].search(text) and _volume(text) is None
        and not find_durations(text) and not _TIME_WORDS.search(text))
    if coated and (plate or re.search(r"\bcoated\s+with\b", text, re.I)):
        coat = _COATED_WITH.search(text) or _COATED_NOUN.search(text)
        what = " ".join(coat.group("what").split()) if coat else ""
        if re.search(r"\d+-?\s?wells?\b|\bwells?\b|\bstrips?\b|\bplates?\b", what, re.I) or \
                re.match(r"(?:onto|on|into|in|to)\b", what, re.I):  # "pre-coated onto the strips"
            what = ""  # "pre-coated 96-well strip plate": the plate's kind, not its coat
        return PlateStart(on=what or "coating", how="coated",
                          target=_target(text, grid), text=text)
    cells = bool(pat["cells"].search(text))
    volume = _volume(text)
    seeded = cells and (bool(pat["passive"].search(text)) or (
        plate and bool(pat["labelled"].match(text))) or (
        prior and bool(pat["seed"].search(text))) or (
        plate and bool(_CELLS_SEEDED.search(text))))
    # "the plate already contains ...": a state before the run needs its cue ("wells
    # containing standards and cells" is where a step dispenses, not the start)
    # ... or the wells as the subject of a finite state verb with cells ("Wells B1-C12
    # contain cells in 100 µL medium": where "wells containing cells" or "the plate that
    # contains cells" may still name a step's target)
    state = bool(pat["state"].search(text)) and (plate or cells) and (
        cells or volume is not None) and (prior or (cells and bool(_FINITE_STATE.search(text))))
    by_hand = bool(pat["by_hand"].search(text) and pat["before_run"].search(text)) and plate \
        and volume is not None
    # "the plate arrives with 100 µL medium per well": what it holds when it comes to the run
    arrives = bool(pat["arrives"].search(text)) and plate and volume is not None
    # "you have cells in 100 µL medium per well in a white plate": the reader's plate, as is
    owned = cells and plate and volume is not None and bool(pat["owner"].search(text))
    standing = cells and volume is not None and bool(pat["cells_in"].search(text))
    if not (seeded or state or by_hand or arrives or owned or standing):
        return None
    media = pat["media"].search(text)
    liquid = " ".join(media.group(0).split()) if media else ""
    if liquid[1:] == liquid[1:].lower():
        liquid = liquid.lower()  # German "Medium"; "DMEM", "Opti-MEM" keep their capitals
    if not liquid and not cells:
        found = _LIQUID_OF.search(text)
        liquid = " ".join(found.group("what").split()) if found else ""
    if cells and not liquid and volume is not None:
        liquid = "medium"  # cells stand in their growth medium; the text names none
    from_layout = bool(re.search(r"\blayout\s+liquid|\b(?:samples?|standards?)\b", text, re.I)
                       and (by_hand or re.search(r"\(by hand\)", text, re.I)))
    how = "by hand" if by_hand or re.search(r"\(by hand\)", text, re.I) else "seeded"
    target = _target(text, grid)
    if from_layout and target == "all":
        target = _LAYOUT_ROLE.get(tuple(sorted({w.lower().rstrip("s") for w in re.findall(
            r"\b(?:samples?|standards?)\b", text, re.I)})), "sample_like")
    return PlateStart(liquid="" if from_layout else liquid, volume_ul=volume,
                      on=_cells(text) if cells else "", target=target,
                      from_layout=from_layout, how=how, text=text)


_LAYOUT_ROLE = {("sample",): "samples", ("standard",): "standards"}
"""A by-hand fill of the samples alone (or the standards alone) goes into their wells."""


def said_before_the_run(text: str) -> bool:
    """The text dates its work before this run ("the day before", "yesterday", "already")."""
    return bool(_patterns()["prior"].search(text))


def told_seeding(start: PlateStart) -> bool:
    """A seeding the procedure tells as its own work ("HepG2 cells were seeded into the
    plates at 8,000 per well in 100 µL medium and left to attach overnight"): cells, a
    per-well volume, the passive seed verb, and no word dating it before the run.  Said in
    the plate work, it is the run's first dispense, not a start."""
    text = start.text
    said = clause_verb(text)  # (the verb the step reader reads as a dispense: "seeded")
    return start.how == "seeded" and start.volume_ul is not None and bool(start.on) and \
        said is not None and said.form == "passive" and ACTIONS.get(said.lemma) == "dispense" \
        and not said_before_the_run(text) and not _DATED_PAST.search(text) \
        and not _patterns()["labelled"].match(text)


def note_plate_start(ctx, text: str, line: int, told: bool = False) -> list[str]:
    """Record the plate start ``text`` states in ``ctx.plate_start``; the clauses that
    state it (to be listed as manual work, not plate steps); [] when it states none.

    ``told``: ``text`` is a sentence of the plate work, where a seeding the text tells
    (:func:`told_seeding`) is a step and no start."""
    if not _CUE.search(text):
        return []  # most sentences: one cheap test
    found: list[str] = []
    for clause in split_clauses(text) or [text]:
        start = read_start(clause, ctx.grid)
        if start is None or (told and told_seeding(start)):
            continue
        start.line = line
        same = next((k for k in ctx.plate_start if _same_state(k, start)), None)
        if same is None:
            ctx.plate_start.append(start)
        elif len(start.on) > len(same.on):
            # "Pre-coated 96-well plate", then "the wells are coated with a capture
            # antibody": one start, said the second time more fully
            ctx.plate_start[ctx.plate_start.index(same)] = start
        found.append(clause)
    if found:
        ctx.plate_phase = True  # the wells hold something: emptying them is plate work
        ctx.plate_mentioned, ctx.tube_context = True, False
    return found


def _same_state(known, start) -> bool:  # noqa: ANN001 - two PlateStart
    """The same sentence, or the same wells in the same state said again ("coated" and
    "capture antibody (coated)": one names what the other only says)."""
    if known.text == start.text:
        return True
    return (known.liquid, known.volume_ul, known.from_layout, known.how, known.target) == (
        start.liquid, start.volume_ul, start.from_layout, start.how, start.target) and (
        known.on in start.on or start.on in known.on
        or known.on in _GENERIC_ON or start.on in _GENERIC_ON)


_GENERIC_ON = frozenset({"", "coating", "coated", "coat"})
"""What a start that only says the plate is coated leaves in the wells: any coating."""


_CUE = gated(r"cell|coated|blocked|by\s+hand|manually|already|contain|hold|arriv|"
             r"(?:comes?|delivered|ship(?:s|ped))\s+with",
             ("cell", "coated", "blocked", "manually", "already", "contain", "hold", "arriv",
              "come", "deliver", "ship"), re.I, probes=(r"by\s+hand",))
"""Words without which no sentence states a plate start ("the plate arrives with ...")."""


__all__ = ["note_plate_start", "read_start", "said_before_the_run"]
