"""Clauses that move liquid: one part of the sentence reader
(:class:`~plateflow.parse.sentence_reader.SentenceReader`).
"""

from __future__ import annotations

import re

from plateflow.assays import without_solvent
from plateflow.model.protocol import (
    DispenseStep,
)
from plateflow.model.quantities import resolve
from plateflow.parse.clauses import (
    _mask_parens,
)
from plateflow.parse.culture_plates import names_culture_plate
from plateflow.parse.fragments import (
    FROM_SOURCE,
    OFF_PLATE_SOURCE,
    held_liquid,
    without_tool,
)
from plateflow.parse.fronted_waits import wait_before_stop
from plateflow.parse.labware import is_labware, names_only_labware
from plateflow.parse.lazy import lazy_re
from plateflow.parse.no_step_clauses import only_manner
from plateflow.parse.paper_forms import fills_a_form
from plateflow.parse.per_layout import per_map
from plateflow.parse.pickups import reservoir_liquid
from plateflow.parse.quantities import (
    find_durations,
    find_temperatures,
    find_volumes,
)
from plateflow.parse.racks import rack_liquid
from plateflow.parse.read_patterns import (
    _DEVICE_OBJECT,
    _INTO_VOLUME_OF,
    _LID_WORDS,
    _LIQUID_DESTINATION,
    _MIX_RATIO,
    _NOT_WELL_VOLUME,
    _PER_WELL,
    _PICKUP,
    _PLATE_INSTRUMENT,
    _REAGENT_HEAD,
    _RESERVOIR,
    _RESERVOIR_NAME,
    _STOP_REAGENT,
    _TUBE_CUES,
    _TUBE_RE,
    _WELLS_OBJECT,
    FINAL_CONCENTRATION,
    PLATE_RE,
    destination,
)
from plateflow.parse.reagents import (
    clean_phrase,
    is_generic,
    is_reagent_phrase,
    resolve_generic,
)
from plateflow.parse.serial_dilution import restrict_to_filled, source_liquid
from plateflow.parse.source_plate_lines import without_source_lines
from plateflow.parse.steps import (
    build_dispense,
    build_incubate,
    build_transfer,
)
from plateflow.parse.stop_objects import restates_stop, stops_no_reaction
from plateflow.parse.time_limit import without_time_limits
from plateflow.parse.vessels import is_replicate_note
from plateflow.parse.well_totals import without_well_total
from plateflow.parse.wells import line_wells

_SEEDING = frozenset({"seed", "plate_out"})
"""Verbs that put cells into wells: a seeding that names no liquid seeds cells."""
_FROM_LAYOUT = lazy_re(r"\(from the layout\)", re.I)
_TO_STOP = lazy_re(r"\bto\s+stop\b|\bstop\s+the\s+reaction\b", re.I)
_WITH_TAIL = lazy_re(r"\b(?:with|using)\s+(.+)$", re.I)
_WASTE = lazy_re(r"\b(?:waste|trash|garbage|discard)\b", re.I)
_PRONOUN_SOURCE = lazy_re(r"^\s*(?:it|them|this)\b", re.I)
_WELLS_PHRASE = lazy_re(
    r"(?:(?:all|each|every|the)\s+)?(?:used\s+|respective\s+|remaining\s+|"
    r"appropriate\s+|corresponding\s+|designated\s+|matching\s+)?(?:well\s+)?"
    r"(?:wells?|lines?|rows?|columns?)|(?:the\s+)?plate", re.I)


class LiquidSteps:
    """Clauses that move liquid in: add, coat, block, fix, stop, develop, place, transfer (the
    liquid out: read_liquid_out). A mixin of the sentence reader; it uses the reader's
    ``ctx``, ``span``, ``sentence`` and its clause helpers.
    """

    def _on_plate(self, clause: str) -> bool:
        """Waiting/mixing/emptying/reading only make sense once liquid is on the plate."""
        ctx = self.ctx
        # "shake on the plate shaker": an instrument's name says nothing of where the liquid is
        masked = _PLATE_INSTRUMENT.sub(" ", _mask_parens(clause))
        if _TUBE_RE.search(masked) and not PLATE_RE.search(masked):
            return False
        if ctx.tube_context and not PLATE_RE.search(masked):
            return False
        return ctx.plate_phase

    # --- liquid in --------------------------------------------------------------------------

    def _is_plate_dispense(self, kind: str, clause: str, dest: str) -> bool:
        ctx = self.ctx
        masked = _mask_parens(clause)
        if names_culture_plate(masked):
            return False  # "200 µL lysis buffer per well of the 24-well culture plate"
        # "a NEST 12 Well Reservoir" is a reservoir, whatever its name says about wells
        dest_masked = _RESERVOIR_NAME.sub(" reservoir", _mask_parens(dest))
        plate = bool(PLATE_RE.search(dest_masked) or _PER_WELL.search(clause)
                     or line_wells(dest_masked) or per_map(masked))
        tube = bool(_TUBE_RE.search(dest_masked) or _TUBE_CUES.search(masked)
                    or _NOT_WELL_VOLUME.search(
                        without_well_total(masked) if ctx.plate_phase else masked) or (
                        FINAL_CONCENTRATION.search(masked) and not (ctx.plate_phase and all(
                            (resolve(v.value) or 0) <= 50 for v in find_volumes(masked)))))
        if not dest.strip():
            # "Add 400 µL of X and 200 µL of Y to each sample tube": the destination is shared
            shared = _RESERVOIR_NAME.sub(" reservoir", destination(_mask_parens(self.text)))
            tube = tube or bool(_TUBE_RE.search(shared) and not PLATE_RE.search(shared)
                                and not _WASTE.search(shared))  # ("aspirate to the waste
            # reservoir, then dispense 300 µL X": the waste is where the emptying goes)
            # "Add 50 µL of sample and 50 µL of conjugate to each well": the wells too
            plate = plate or bool(not tube and (PLATE_RE.search(shared) or line_wells(shared)))
        small_volume = any((resolve(v.value) or 0) <= 300 for v in find_volumes(dest))
        if not plate and ((_LIQUID_DESTINATION.match(dest_masked) and not small_volume)
                          or _MIX_RATIO.search(masked)):
            return False  # "add the substrate to the buffer 1:100": making a reagent
        if kind in {"coat", "block"} and not tube:
            return True
        if tube and not plate:
            return False
        if plate:
            return True
        if not ctx.plate_phase:
            return bool(PLATE_RE.search(masked)) or (ctx.plate_mentioned and not ctx.tube_context)
        if ctx.tube_context:
            return False
        volume = [v for v in find_volumes(masked) if v.per != "other"]
        return not volume or (resolve(volume[0].value) or 0) <= 1000

    def _do_dispense(self, verb: str, clause: str, obj: str, reagent_text: str,
                     section: str, kind: str = "dispense") -> bool:
        ctx = self.ctx
        if verb in {"pipette", "pipet"} and re.match(r"^\s*(?:up\s+and\s+down|it|them)\b", obj,
                                                      re.I) or only_manner(obj):
            # "pipette up and down" mixes; "pipette gently", "dispense slowly down the wall"
            # say how the addition already written is done: no new liquid
            return False
        if verb in {"apply", "add", "attach"} and _LID_WORDS.search(_mask_parens(obj)) and \
                not find_volumes(obj):
            # "Apply a plate sealer", "add a new adhesive strip": a lid, no liquid
            return self._do_cover(verb, clause, obj, reagent_text, section)
        if verb in {"load", "fill", "top"} and _DEVICE_OBJECT.match(obj) or \
                verb == "fill" and fills_a_form(obj):
            # "Fill the pipetter", "Load your plate", "Fill in the plate map": no liquid moves
            self._manual_clause(verb, obj, clause)
            return False
        dest = destination(obj if reagent_text is obj else f"{obj}")
        if not self._is_plate_dispense(kind, clause, dest):
            self._manual_clause(verb, obj, clause)
            return False
        source = reagent_text
        with_match = _WITH_TAIL.search(obj)
        if kind in {"coat", "block", "stop"}:
            adding = re.search(r"\bby\s+adding\s+(.+)$", obj, re.I)
            if adding:
                source = adding.group(1)
            elif with_match:
                source = with_match.group(1)
            elif kind != "coat" and not find_volumes(obj):
                source = ""
        elif with_match and _WELLS_OBJECT.match(obj):
            source = with_match.group(1)  # "top up every well with 200 µL", "fill rows 4-11 with X"
            dest = obj[:with_match.start()]  # the wells filled ("... with X to limit evaporation")
        elif with_match and reagent_text is not obj and _WELLS_OBJECT.match(reagent_text):
            # the passive: "the outer wells are filled with 200 µL water": the subject is the
            # wells, the liquid follows "with"
            source = with_match.group(1)
            dest = f"{reagent_text.strip()} {obj[:with_match.start()]}".strip()
        if kind in {"develop", "incubate_in"}:
            inside = re.search(r"\b(?:in|with|using)\s+(.+)$", obj, re.I)
            source = inside.group(1) if inside else ""
        if kind == "dispense" and _PRONOUN_SOURCE.match(source):
            source = ""
        reagent = without_tool(clean_phrase(source))
        if kind == "coat" and reagent and names_only_labware(reagent):
            reagent = ""  # "Coat the plates overnight": the plate is coated, its liquid unnamed
        if reagent and is_labware(reagent) and not find_volumes(clause):
            self._manual_clause(verb, obj, clause)  # "Load a 384-well plate": the deck, no liquid
            return False
        pickup = self.pickup if not find_volumes(clause) else None
        if pickup and (not reagent or is_generic(reagent)):
            clause = f"{pickup}, {clause}"
            picked = _PICKUP.search(pickup)
            liquid = clean_phrase(re.sub(r"^\s*\S+\s+", "", pickup[:picked.start()])) \
                if picked else ""
            if liquid and is_reagent_phrase(liquid):
                reagent = liquid
            liquid = "" if reagent else clean_phrase(reservoir_liquid(
                self.text[:self.text.find(pickup)] if pickup in self.text else ""))
            if liquid and is_reagent_phrase(liquid):
                reagent = liquid  # "Fill the trough with X, take up 50 µL and add to the wells"
        if pickup:
            self.pickup = None
            self.block_pickup = None
        reservoir = _RESERVOIR.search(clause)
        if reservoir and (not reagent or re.fullmatch(r"(?:reservoir\s*|R)\d+", reagent, re.I)):
            reagent = ctx.explicit_reservoirs.get(int(reservoir.group(1)), "")
        if (not reagent or is_labware(reagent)) and "rack" in clause.lower():
            reagent = rack_liquid(clause, ctx.racks)  # "from tube rack 1": what the rack holds
        if _WELLS_PHRASE.fullmatch(reagent):
            reagent = ""  # "fill the respective well lines": the wells, not a liquid
        if reagent and not is_reagent_phrase(reagent):
            reagent = ""  # a clause leftover ("well.", "before.") names no liquid
        if not reagent and self.group:
            reagent = self.group
        if reagent or kind not in {"block", "stop"}:
            # (a block or a stop that names no liquid is no use of the liquid last prepared)
            reagent = resolve_generic(reagent, ctx.subject)
        if not reagent:
            if kind == "block":
                reagent = "blocking buffer"
            elif kind == "stop":
                reagent = "stop solution"
            elif kind == "coat":
                reagent = "coating solution"
            elif verb in _SEEDING:
                reagent = "cells"  # "Seed 100 µL per well at 1e4 cells/well": what is seeded
        if _TO_STOP.search(clause):
            kind = "stop" if kind == "dispense" else kind
        if kind == "dispense" and _STOP_REAGENT.search(without_solvent(reagent)) and \
                "stop" not in reagent.lower():
            kind = "stop"  # an acid or base added after the substrate stops the reaction
        if kind == "stop" and "stop" not in reagent.lower():
            reagent = f"{reagent} (stop solution)"
        already = _INTO_VOLUME_OF.match(dest) if kind == "dispense" else None
        if already and is_reagent_phrase(clean_phrase(already.group("liquid"))):
            # "add 10 µL sample into 190 µL of reagent" in the wells: the reagent goes in first
            first = clean_phrase(already.group("liquid"))
            self._emit(build_dispense(already.group(0), first, "each well", ctx.subject, ctx.grid),
                       already.group(0))
            clause = clause.replace(already.group(0), "the wells")
        step = build_dispense(clause, reagent, without_source_lines(dest or obj, clause),
                              ctx.subject, ctx.grid)  # ("sample column 1 -> assay columns 3")
        if kind == "block" and not source.strip():
            step.warnings.append("the blocking liquid is not named; loading 'blocking buffer'")
        if reservoir and not step.from_layout:
            step.reservoir = int(reservoir.group(1))
        if _FROM_LAYOUT.search(clause) and not step.from_layout:
            step.from_layout = True
            step.target = "sample_like"
        self._emit(step, clause, restated=not find_volumes(clause))
        ctx.plate_phase = True
        self.plate_dispense_here = True
        timed = bool(find_durations(clause) or find_temperatures(clause))
        wants_wait = kind in {"develop", "incubate_in"} or (
            kind in {"coat", "block"} and timed) or (
            kind == "dispense" and bool(find_durations(without_time_limits(_mask_parens(clause)))))
        if wants_wait:
            self._emit(build_incubate(clause), clause)
        return True

    def _do_coat(self, verb, clause, obj, reagent_text, section) -> bool:
        if is_replicate_note(obj):
            return False  # "Coat in triplicate": the replicates of the dispense just read
        return self._do_dispense(verb, clause, obj, reagent_text, section, kind="coat")

    def _do_block(self, verb, clause, obj, reagent_text, section) -> bool:
        if self.plate_dispense_here and not find_volumes(obj) and not re.search(
                r"\b(?:with|using|by\s+adding)\b", obj, re.I):
            # "Add 200 µL Reagent Diluent and block 1 h at 37 °C": the block is the wait
            self._emit(build_incubate(clause), clause)
            return True
        return self._do_dispense(verb, clause, obj, reagent_text, section, kind="block")

    def _do_fix(self, verb, clause, obj, reagent_text, section) -> bool:
        """"Fix the cells with 100 µL 4% formaldehyde for 20 min" adds the fixative (then
        waits); "Fix for 10 min" once the fixative is in the wells is the wait alone."""
        if re.search(r"\b(?:with|using|in)\b", obj, re.I) or find_volumes(obj):
            return self._do_dispense(verb, clause, obj, reagent_text, section, kind="coat")
        if self.ctx.plate_phase and find_durations(obj):
            self._emit(build_incubate(clause), clause)
            return True
        self._manual_clause(verb, obj, clause)
        return False

    def _do_stop(self, verb, clause, obj, reagent_text, section) -> bool:
        if stops_no_reaction(obj):
            return False  # "Stop shaking.", "stop the timer": the end of the wait before
        if restates_stop(obj, self.span.start, self.ctx.drafts):
            return True  # "Add 50 µL stop liquid, the reaction is terminated": its effect
        if not self.ctx.plate_phase:
            self._manual_clause(verb, obj, clause)
            return False
        wait = wait_before_stop(self.ctx, clause)  # "stopped after 15 min with X"
        if wait is not None:
            self._emit(build_incubate(wait), clause)
        return self._do_dispense(verb, clause, obj, reagent_text, section, kind="stop")

    def _do_develop(self, verb, clause, obj, reagent_text, section) -> bool:
        if not self.ctx.plate_phase and not PLATE_RE.search(clause):
            self._manual_clause(verb, obj, clause)
            return False
        if re.match(r"^\s*(?:in|with|using)\s+", obj, re.I) and _REAGENT_HEAD.search(obj) or \
                find_volumes(obj):
            return self._do_dispense(verb, clause, obj, reagent_text, section, kind="develop")
        self._emit(build_incubate(clause), clause)
        return True

    def _do_transfer(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if re.match(r"^\s*(?:the\s+)?(?:micro)?plates?\s+(?:to|onto|into|in)\b", obj, re.I):
            return self._do_place("place", clause, obj, reagent_text, section)
        # (re.I: ``low`` is lower case, and "from a1-a3" names wells as well as "from A1-A3")
        in_plate = re.search(
            r"\bfrom\s+(?:the\s+)?(?:each\s+)?(?:wells?|columns?|rows?|[A-P]\d{1,2})\b|"
            r"\bfrom\s+(?:the|this|that|each)\s+(?:assay\s+|first\s+|original\s+)?"
            r"(?:micro)?(?:plate|wells?)\b|"
            r"\b(?:next|adjacent|following)\s+(?:wells?|columns?|rows?)\b|serial", low, re.I) or \
            re.search(r"\b(?:in|of)\s+(?:each|every|all(?:\s+the)?|the)\s+wells?\b", reagent_text,
                      re.I)
        # ("the supernatant in each well is transferred to the final plate": well to well)
        source = FROM_SOURCE.search(clause)
        if source and OFF_PLATE_SOURCE.search(source.group(1)):
            # "Transfer 50 µL of X from column 1 of the reservoir to A1": a dispense; with no
            # liquid named, of what the source holds ("20 µL from the culture tubes")
            if not re.sub(r"[\d.,]+\s*(?:µl|ul|ml)\b", "", clean_phrase(reagent_text) or "",
                          flags=re.I).strip():
                reagent_text = held_liquid(source.group(1)) or reagent_text
            return self._do_dispense(verb, clause, obj, reagent_text, section)
        before = self.text[:self.text.find(clause)] if clause in self.text else ""
        named_wells = bool(line_wells(destination(obj))) and bool(line_wells(before))
        if (in_plate or named_wells) and self.ctx.plate_phase:
            reagent = clean_phrase(reagent_text)
            unnamed = not reagent or re.fullmatch(
                r"(?:the\s+)?(?:contents?|mixture|it|them)", reagent, re.I) or line_wells(reagent)
            if unnamed:
                # what the source wells hold: the subject, else the liquid last added
                last = next((d.step.reagent for d in reversed(self.ctx.drafts)
                             if isinstance(d.step, DispenseStep)), "")
                reagent = self.ctx.subject or last
            step = build_transfer(clause, reagent, before, self.ctx.grid)
            restrict_to_filled(step, self.ctx.drafts, clause)  # "from row A": its filled wells
            held = source_liquid(step, self.ctx.drafts) if unnamed else ""
            if held:
                # the liquid in the source wells, not the one added last nor one prepared at
                # the bench earlier ("Virus is diluted ..." before the serum's dilution series)
                step.reagent = held
            self._emit(step, clause)
            return True
        return self._do_dispense(verb, clause, obj, reagent_text, section)
