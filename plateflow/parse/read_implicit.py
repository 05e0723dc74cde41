"""Sentences with no verb of their own: one part of the sentence reader
(:class:`~plateflow.parse.sentence_reader.SentenceReader`).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import (
    DispenseStep,
    LidStep,
)
from plateflow.model.quantities import resolve
from plateflow.parse.clauses import (
    _mask_parens,
)
from plateflow.parse.fronted_places import fronts_a_place, is_fronted_condition, is_fronted_place
from plateflow.parse.fronted_waits import longest_verbless_wait
from plateflow.parse.labware import is_labware
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lead_times import without_lead_time
from plateflow.parse.no_step_clauses import (
    bounds_an_analysis,
    denies_a_wait,
    holds_liquid,
    states_a_recipe,
    without_hurry,
)
from plateflow.parse.quantities import (
    find_durations,
    find_temperatures,
    find_volumes,
    find_wavelengths,
)
from plateflow.parse.read_cycles import cycle_steps, read_cycle
from plateflow.parse.read_patterns import (
    _DECK_HOLD,
    _MODAL,
    _PERSONAL_PROSE,
    _READ_CUES,
    _RECIPE_TABLE,
    _RESERVOIR,
    _SUBORDINATE,
    _TUBE_CUES,
    _TUBE_RE,
    PLATE_RE,
    _short,
    destination,
)
from plateflow.parse.read_shake import MODAL_BEFORE_READ
from plateflow.parse.reagents import (
    clean_phrase,
    is_reagent_phrase,
    resolve_generic,
    sample_like_target,
)
from plateflow.parse.segment import Sentence
from plateflow.parse.steps import (
    build_dispense,
    build_incubate,
    build_read,
    build_shake,
    build_wash,
)
from plateflow.parse.verbs import ACTIONS, lemma
from plateflow.parse.well_states import contents_warning, places_a_liquid, states_well_contents
from plateflow.parse.well_totals import FINAL_AFTER, is_final_volume
from plateflow.parse.wells import line_wells

PREPARATION_NOTE = lazy_re(
    r"(?<![\d:])1\s*:\s*\d{1,6}(?![\d:])"  # a dilution ratio, "1:2", "1 : 100" (not a time)
    r"|\d+(?:[.,]\d+)?\s*(?:->|→|to|-|,)\s*\d+(?:[.,]\d+)?\s*(?:pg|ng|µg|ug|mg|g|m?iu|u)"
    r"\s*/\s*m?l\b"  # a series' ends, "600 -> 9.4 pg/ml"
    r"|\b\d+\s*-?\s*fold\s+(?:serial\s+)?(?:dilution|series)", re.I)
"""A preparation said without a verb: a dilution ratio, a standard series' range."""
_LID_ONLY = lazy_re(
    r"^\s*(?:(?:a|an|the)\s+)?(?:(?:new|fresh|clean|another)\s+)?(?:(?:adhesive|sealing|plate|"
    r"plastic)\s+)*(?:strip|sealer|seal|lid|cover|film|foil)(?:\s+on)?\s*[.,;:]?\s*$", re.I)
"""A clause that is only a lid ("new adhesive strip", "fresh plate sealer", "lid on")."""
_PREPARED_LIQUID = lazy_re(
    r"^\s*(?P<name>[A-Za-z][\w+/.-]*(?:\s+[A-Za-z][\w+/.-]*){0,3})\s*[:=,]?\s*\(?\s*1\s*[:/]\s*\d")
"""A verbless dilution that opens with its liquid: "cap Ab 1:180 in PBS", "HRP conj 1/2000"."""
_BROUGHT_TO = lazy_re(r"\b(?:pre-?)?(?:warmed|heated|cooled|chilled|brought|equilibrated)\s+"
                      r"(?:up\s+)?to\b", re.I)
"""A participle that says what temperature a liquid (or a chamber) was brought to."""
_END_POINT = lazy_re(r"[,;]?\s*\buntil\b[^,;.]*", re.I)  # "..., until the wells are blue"
_TIME_LABEL = lazy_re(r"[\s-]*(?:reads?|readings?|time\s*-?\s*points?|measurements?|values?|"
                      r"data|signals?|images?|scans?)\b", re.I)
"""What follows a time that names a read, not a wait: "use the 40 min read", "the 2 h value"."""
_SOURCE_NAMED = lazy_re(
    r"\s*(?:of\s+)?from\s+(?:the\s+|each\s+|every\s+)?(?P<what>[A-Za-z][\w-]*(?:\s+[A-Za-z][\w-]*)?)"
    r"\s+(?:columns?|wells?|tubes?|rows?)\b", re.I)
"""A source that names the liquid: "100 µL from each sample column of the slot 4 plate"."""
_FROM_VESSEL = lazy_re(
    r"\bfrom\s+(?:the\s+)?(?:[\w-]+\s+){0,3}?(?:tubes?|racks?|reservoirs?|troughs?|vials?|"
    r"bottles?)\b(?:\s+(?:column\s+|position\s+)?[A-P]?\d{1,2}\b)?", re.I)
"""Where a run sheet's liquid comes from ("from tube rack A1", "from reservoir column 1")."""
_IN_PLATE = lazy_re(r"\b(?:rows?|columns?|wells?|plate)\b", re.I)
"""Work in the plate's own wells ("continue the 2-fold dilution down to row G"): no tube prep."""

_MADE_UP = lazy_re(
    r"^\W*(?P<name>[A-Za-z][\w+/.-]*(?:\s+[A-Za-z(][\w+/.()-]*){0,4}?)\s*,?\s+"
    r"\d+(?:[.,]\d+)?\s*(?:pg|ng|[µμu]g|mg|[mµμun]M|%|m?U|IU)(?:\s*/\s*m[lL])?\s+in\s+\w", re.I)
"""A verbless liquid made up at a strength in a buffer: "RSV pre-F protein 2 ug/mL in 50 mM
carbonate -- 11 mL", "capture Ab 4 µg/mL in PBS" (a bench card's preparation line)."""

_DILUTION_AFTER = lazy_re(r"[\s,]*\(?\s*1\s*[:/]\s*\d[\d,.]*\s*\)?\s*(?:dilution|dil\.?)?[\s,]*$",
                          re.I)
"""A dilution ratio after the liquid of a verbless note: "2nd Ab 1:5000", "HRP (1/4000)"."""


_PLATE_DONE_WITH = lazy_re(
    r"^\s*(?:the\s+)?(?:plates?|wells?)\s+(?P<verb>[a-z]+ed)\s+(?:with|in)\b(?P<rest>.*)$", re.I)
_PLATE_WITH = lazy_re(r"^\s*(?:the\s+)?(?:plates?|wells?)?\s*(?:with|in|to)?\s*$", re.I)




_STAGE_WORDS = (" step", " stage", " phase", " part")
"""The last word of what stands before a volume that names a part of the assay, no liquid."""


def _without_participles(name: str) -> str:
    """A notebook's verbless liquid with the participle of its addition taken off: "TMB
    added" -> "TMB", "coated plate with" -> "" (the liquid follows the volume)."""
    words = name.split()
    if not words:
        return name
    last = words[-1].lower()
    if last.endswith("ed") and ACTIONS.get(lemma(last) or "") in _ADDITION:
        return " ".join(words[:-1]).rstrip(" ,")
    subject = _PLATE_DONE_WITH.match(name)  # "Plate coated with antigen": the liquid it got
    if subject and ACTIONS.get(lemma(subject.group("verb")) or "") in _ADDITION:
        return subject.group("rest").strip()
    first = words[0].lower()
    if first.endswith("ed") and ACTIONS.get(lemma(first) or "") in _ADDITION and \
            _PLATE_WITH.match(" ".join(words[1:])):
        return ""
    return name


_ADDITION = frozenset({"dispense", "coat", "block"})
class ImplicitSteps:
    """Sentences with no verb of their own: implicit dispenses, nominal washes, late volumes,
    verbless lines and table rows. A mixin of the sentence reader; it uses the reader's
    ``ctx``, ``span``, ``sentence`` and its clause helpers.
    """

    # --- sentences without a verb ----------------------------------------------------------

    def _implicit(self, clause: str, section: str) -> bool:
        """A clause with no verb: "50 µL TMB, 30 min RT", "37 °C, 60 min", "A595", "x3 washes".

        Terse notes leave the verb out; the quantities say what is meant.  Only once
        something is on the plate (or the clause names the wells), never in
        preparation sections, and never for descriptive text (modal verbs, storage).
        """
        ctx = self.ctx
        clause = without_lead_time(clause)  # "45 min before harvest: 10 uL X into E2-G2"
        heading = self.sentence.heading or ""
        plate_wait = section == "manual" and ctx.drafts and not find_volumes(clause) and \
            ctx.drafts[-1].block == self.sentence.block  # "Seed ... plate. Overnight, 37C."
        if (section in {"manual", "manual_tag"} and not plate_wait) or self.manual_here or getattr(
                self, "recipe_rows", False) or (_RECIPE_TABLE.search(heading) and re.search(
                    r"\b(?:prepar\w*|make|mak\w+|combin\w*|mix|tubes?|vials?)\b", heading, re.I)):
            return False  # "we prepare 600 µL, a 100 µL extra": quantities of the preparation
        masked = _mask_parens(clause)
        if ctx.plate_phase and _LID_ONLY.match(clause):
            # "...; new adhesive strip; 2 h at RT": the lid goes on for the incubation after
            # it (before the tube test: "strip" is a tube word there)
            self._emit(LidStep(action="on"), clause)
            return True
        # a run sheet's source ("5 µL X from tube rack A1 into A1") is no tube work
        placed = _FROM_VESSEL.sub(" ", masked) if "from" in masked else masked
        said = _END_POINT.sub(" ", masked) if "until" in masked else masked  # ("are": no remark)
        said = without_hurry(said)  # "..., as fast as you can": a manner, no modal remark
        if (_MODAL.search(said) and (
                "efore" not in said or _MODAL.search(MODAL_BEFORE_READ.sub(" ", said)))) \
                or _TUBE_CUES.search(masked) or (
                _TUBE_RE.search(placed) and not PLATE_RE.search(placed)):
            return False
        if states_a_recipe(clause) or (_SUBORDINATE.match(clause) and not fronts_a_place(clause)):
            # ("To the blank wells, 100 uL PBS": a place, no purpose)
            return False
        first_volume = find_volumes(masked)
        if _PERSONAL_PROSE.search(masked[:first_volume[0].start] if first_volume else masked):
            return False  # "In this case, we prepare 600 µL": prose with its own verb
        volumes = [v for v in find_volumes(masked) if v.per != "other"
                   and (resolve(v.value) or 0) <= 1000]
        if not volumes and "(" in clause:  # "Anti-IgG-HRP 1/4000 (100 µL per well) 1 h"
            volumes = [v for v in find_volumes(clause) if v.per == "well"
                       and (resolve(v.value) or 0) <= 1000][:1]
        on_plate = ctx.plate_phase or ctx.plate_mentioned or bool(PLATE_RE.search(masked)) or (
            bool(volumes) and bool(line_wells(masked)))  # "20 µL culture into B2-G10": wells
        if volumes and holds_liquid(masked[:volumes[0].start]):
            return False  # "96-well, cells in 100 µL medium": what the wells hold, no addition
        if volumes and (is_final_volume(masked, volumes[0]) or is_final_volume(clause, volumes[0])):
            # "clear 96-well plate, 100 µL final; reader ...": the wells' total, a fact of the
            # plate's setup (as read_implicit's FINAL_AFTER), no liquid to add
            self._add_manual(clause)
            return True
        if volumes and (on_plate or volumes[0].per == "well"):
            return self._implicit_dispense(clause, volumes[0])
        if not ctx.plate_phase:
            return False
        waves = find_wavelengths(clause)
        if waves and (re.fullmatch(r"[\s,;.:()-]*(?:OD|A|Abs\.?)?\s?\d{3}[\s\w,;.:()/-]*", masked)
                      or _READ_CUES.search(clause) or re.search(r"\bread", clause, re.I)):
            if not re.search(r"\b(?:also\s+work|acceptable|alternatively|instead|between|capable|"
                             r"able\s+to|suitable|compatible|equipped)\b", clause, re.I):
                cycle = read_cycle(clause)  # "Start reading at once, every 2 min for 1 h"
                for step, named in cycle_steps(clause, cycle, None) if cycle else [
                        build_read(clause)]:
                    self._emit(step, clause, mode_named=named)
                return True
            return False
        if denies_a_wait(clause) or bounds_an_analysis(masked):
            return False  # "No wait more than 5 min": a limit; "slope from 5-25 min": the data
        longest = longest_verbless_wait(masked)  # "Drug exposure, 37 °C, 72 h": a week at most
        durations = [d for d in find_durations(masked) if (resolve(d.value) or 0) <= longest
                     and not _TIME_LABEL.match(masked, d.end)]
        temperatures = find_temperatures(masked)
        if durations or temperatures:
            if temperatures and not durations and (not re.search(
                    r"incubat|shak|heat|plate|rpm|dark|cover|seal|lid", clause, re.I) or re.search(
                    r"\bto\s+(?:come|reach|warm|return|equilibrate)\b", clause, re.I)):
                return False  # "(reagents and) assay plate to come to room temperature": no wait
            if temperatures and not durations and _DECK_HOLD.search(clause) and not re.search(
                    r"incubat|shak|rpm|dark", clause, re.I):
                return False  # "plate back on the temperature module, kept at 23 °C": deck state
            if temperatures and not durations and _BROUGHT_TO.search(clause) and \
                    not PLATE_RE.search(masked):
                return False  # "substrate, warmed to 37 °C in the dark": how a liquid is kept
            if re.search(r"\bshak|\bmix|orbital|agitat|\brpm\b", clause, re.I) and not temperatures:
                self._emit(build_shake(clause), clause)  # "orbital shake 30 s at 300 rpm"
                return True
            self._emit(build_incubate(clause), clause)
            self._nominal_wash(clause)
            return True
        return self._nominal_wash(clause)

    def _implicit_dispense(self, clause: str, volume) -> bool:
        ctx = self.ctx
        before = re.sub(r"^\s*(?:then|next|first|finally|after\s+that|afterwards|and)\b[\s,]*",
                        "", clause[:volume.start], flags=re.I).strip(" ,;:-–—(")
        before = _without_participles(before)  # "12:55 Goat anti-mouse IgG-HRP added, 100 µL"
        if before and is_labware(before.rstrip(" -–—:=")):
            before = ""  # "Right pipette - 100 µL X into B1-H1": the instrument, not the liquid
        if before.lower().rstrip(" :=-").endswith(_STAGE_WORDS):
            # "Enzymatic step 15 µL, final volume 20 µL": the size of a part of the assay
            self._add_manual(clause)
            return True
        # "Blanks: 100 µL PBS", "outer wells (row A, col 1) = 200 µL PBS": the left side names
        # the wells, the liquid follows the volume
        if FINAL_AFTER.match(clause, volume.end) and (
                not before or PLATE_RE.search(before) or is_labware(before)):
            # "Plate: 384-well OptiPlate, 25 µL final per well": what the wells end with, a
            # fact of the plate's setup, no liquid to add
            self._add_manual(clause)
            return True
        label = clause[:volume.start].rstrip().endswith((":", "=", "→", "->"))
        described = label and bool(line_wells(before.rstrip("=→>- ")))
        if re.match(r"^\s*(?:the|this|these|those|it|they|we|you|i|there|he|she|our|my)\b",
                    clause, re.I) and not described:
            return False  # prose without an instruction verb: reported, not guessed
        condition = before if before and is_fronted_condition(before) else ""
        if before and not label and re.search(r"[A-Za-z]{2}", before) and not condition and \
                not is_fronted_place(before):  # ("Into E2-G2 (max release), 10 uL X": the place)
            # "2nd Ab 1:5000, 100 ul": the liquid; its dilution is the bench's preparation
            reagent = clean_phrase(_DILUTION_AFTER.sub("", before) or before)
        else:
            reagent = clean_phrase(clause[volume.start:])
            if label:
                # "= 200 µL PBS only, evaporation barrier, no cells": the liquid, not remarks
                reagent = re.sub(r"\s*\([^)]*\)|\s+only$", "",
                                 re.split(r"\s*[,;]\s*", reagent)[0], flags=re.I).strip()
            if label and before and not reagent:
                reagent = clean_phrase(before)
        reservoir = _RESERVOIR.search(clause)
        if reservoir:
            named = ctx.explicit_reservoirs.get(int(reservoir.group(1)))
            if named and (not reagent or re.match(r"^(?:from\s+)?R?\d", reagent)):
                reagent = named
        if re.fullmatch(r"(?:from\s+)?R\d{1,2}|(?:(?:into|to|in)\s+)?(?:(?:all|each|every|per|the)"
                        r"\s+)?(?:used\s+)?wells?", reagent, re.I):
            reagent = ""
            if label and before:  # "streptavidin-HRP: 100 µl each well": the label is the liquid
                reagent = clean_phrase(before)
        if not reagent and (source := _SOURCE_NAMED.match(clause, volume.end)) and \
                is_reagent_phrase(source.group("what")):
            reagent = source.group("what")  # "100 µL from each sample column of plate 2"
        if not reagent and self.group:
            reagent = self.group
        if not reagent and (same := [d.step for d in ctx.drafts_at(self.sentence.start)
                                     if isinstance(d.step, DispenseStep)]):
            reagent = same[-1].reagent  # "Add 100 µL X to columns 1-6, 50 µL to columns 7-12"
        reagent = _without_participles(reagent) or reagent  # "100 µl sera added per well"
        reagent = resolve_generic(reagent, ctx.subject)
        where = before if described else destination(clause) or clause
        if not described and before and where != clause and not line_wells(where) and \
                line_wells(before):
            # "standards: columns 1-2, 50 µL per well": the wells stand before the volume, and
            # the "per well" after it names no wells of its own
            where = before
        step = build_dispense(clause, reagent, where, ctx.subject, ctx.grid)
        if reservoir and not step.from_layout:
            step.reservoir = int(reservoir.group(1))
        self._emit(step, clause)
        ctx.plate_phase = True
        self.plate_dispense_here = True
        rest = f"{clause[volume.end:]} {condition}".rstrip()  # ("In the dark, ...": its wait's)
        if find_durations(_mask_parens(rest)) or (
                find_temperatures(rest) and re.search(r"incubat|shak|rpm|dark", rest, re.I)):
            self._emit(build_incubate(rest), rest)
        self._nominal_wash(rest)
        return True

    def _nominal_wash(self, clause: str) -> bool:
        """"... and the same four washes" / "3 washes": a wash named by its count."""
        match = re.search(r"\b(?P<same>the\s+same\s+)?(?P<n>\d+|one|two|three|four|five|six|"
                          r"seven|eight|nine|ten)\s+(?:more\s+)?(?:washes|wash\s+cycles|rinses)\b",
                          clause, re.I)
        if not match:
            return False
        step, info = build_wash(clause[match.start():])
        self._emit(step, clause, inherit=bool(match.group("same")), named=info["named"])
        return True

    def _late_volume(self, text: str, sentence: Sentence) -> None:
        """"Incubate in X for 2 h. I do 1/10 dilutions (50 ul/well)": the volume comes later."""
        per_well = [v for v in find_volumes(text) if v.per == "well"]
        if not per_well:
            return
        for draft in reversed(self.ctx.drafts[-3:]):
            if draft.span.start >= sentence.start:
                continue
            step = draft.step
            if isinstance(step, DispenseStep):
                if step.volume_ul is None and draft.block == sentence.block:
                    step.volume_ul = per_well[0].value
                    step.warnings = [w for w in step.warnings if not w.startswith("no volume")]
                    step.warnings.append(f"volume taken from the next sentence: {per_well[0].text}")
                return

    def _verbless(self, text: str, section: str = "normal") -> None:
        masked = _mask_parens(text)
        volumes = find_volumes(masked)
        if volumes and PLATE_RE.search(masked) and not re.match(
                r"^\s*(?:a\s+)?total\b", text, re.I) and not any(
                is_final_volume(masked, v) for v in volumes):
            if self.ctx.drafts_at(self.sentence.start):
                return
            self.ctx.warn(f"line {self.sentence.line}: this sentence names a volume and the "
                          f"plate but was not read as a step: '{_short(text)}' (write it as an "
                          "instruction, e.g. 'Add 100 µL of X to each well')")
            return
        if states_well_contents(text) and not self.ctx.drafts_at(self.sentence.start):
            self._add_manual(self.clean(self.sentence.raw))  # as plate setup: what wells hold
            if warning := contents_warning(self.sentence.line, text, _short(text)):
                self.ctx.warn(warning)
            return
        if places_a_liquid(text) and not self.ctx.drafts_at(self.sentence.start):
            self._add_manual(self.clean(self.sentence.raw))  # "X goes in column 1": the layout
            return
        made_up = _MADE_UP.match(text)
        if (PREPARATION_NOTE.search(text) or made_up) and not _IN_PLATE.search(text) and \
                not self.ctx.drafts_at(self.sentence.start):
            # "Std: 7 pts, 600 -> 9.4 pg/ml (1:2 in RD)", "Samples 1:2 in diluent": a bench
            # card's preparation, said without a verb; listed as MANUAL work, not dropped,
            # in the words of the text (the reader's copy has "->" as a comma)
            self._add_manual(self.clean(self.sentence.raw))
            prepared = _PREPARED_LIQUID.match(text) or made_up
            name = clean_phrase(prepared.group("name")) if prepared else ""
            if name and is_reagent_phrase(name) and sample_like_target(name) is None:
                # "cap Ab 1:180 in PBS -> 4 ug/ml": the liquid a next step that names none uses
                self.ctx.subject = name
            return
        if section in {"manual", "manual_tag"} and not self.ctx.drafts_at(
                self.sentence.start) and (find_durations(masked) or find_temperatures(masked)):
            # "Boiling water bath 15 min", "Ice, 5 min": a step of the bench work an
            # off-plate or preparation section lists, said without a verb: MANUAL, in its words
            self._add_manual(self.clean(self.sentence.raw))
