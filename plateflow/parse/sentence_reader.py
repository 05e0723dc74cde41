"""Manual or instrument: what one sentence asks for, clause by clause.

A sentence is split into clauses where a new verb starts ("Add X to each well,
cover the plate, and shake ..."); each clause's verb (see :mod:`plateflow.parse.verbs`)
and its context decide whether it is plate work (an instrument step), preparation
(a manual step) or neither (a note, a description, a reagent list):

* liquid goes to the robot only when it goes into wells: a destination in tubes,
  vials or bottles, "per ml of", or a preparation section makes it manual;
* waiting, shaking, emptying and reading need something on the plate: before the
  first liquid reaches the plate they are tube work (manual);
* coating and blocking on the plate are instrument steps; "develop in X" and
  "incubate in X" add X and then wait;
* notes, warnings, conditional or optional remarks and alternatives are not steps.

This module reads a sentence and splits it into clauses; one clause is read in
:mod:`plateflow.parse.read_clause`, and the step handlers are the other ``read_*``
parts (liquids, plate operations, notes, implicit steps, emitting a draft).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import ReadStep, Span
from plateflow.parse import trailing_conditions as conditions
from plateflow.parse.calculations import is_calculation
from plateflow.parse.clauses import (
    _fold_wash_details,
    _mask_parens,
    _share_wash_object,
    cycle_count_to_wash,
    plate_pronouns,
    split_clauses,
)
from plateflow.parse.colon_lists import colon_list as _colon_list
from plateflow.parse.colon_lists import fronted_context
from plateflow.parse.context import ParseContext
from plateflow.parse.deck_map_lines import RESERVOIR_WORD, read_deck_map_line
from plateflow.parse.fragments import one_action
from plateflow.parse.fronted_waits import fronted_wait
from plateflow.parse.hand_steps import hand_kind
from plateflow.parse.incubation import (
    darkness_after_incubation,
    darkness_of_the_sentence,
    shaking_of_the_sentence,
)
from plateflow.parse.label_objects import plate_label_as_object
from plateflow.parse.labware import strip_fronted_instrument
from plateflow.parse.lazy import lazy_re
from plateflow.parse.light_verbs import plain_step
from plateflow.parse.materials_preparations import states_a_preparation
from plateflow.parse.medium_changes import medium_change_as_steps
from plateflow.parse.methods_prose import after_which, fronted_washes
from plateflow.parse.mixing import mix_after_dispense
from plateflow.parse.negations import after_negation
from plateflow.parse.nominal_steps import nominal_wash, purpose_step, verbal_step
from plateflow.parse.parallel_work import strip_parallel_work
from plateflow.parse.plan_cues import plan_cues_of_the_sentence
from plateflow.parse.plate_headings import plate_heading
from plateflow.parse.plate_start import note_plate_start
from plateflow.parse.plates import PlatePlan, read_in_plates
from plateflow.parse.quantities import find_temperatures, find_volumes, find_wavelengths
from plateflow.parse.read_clause import ClauseSteps
from plateflow.parse.read_emit import StepEmitter
from plateflow.parse.read_implicit import PREPARATION_NOTE, ImplicitSteps
from plateflow.parse.read_liquid_out import LiquidOutSteps
from plateflow.parse.read_liquids import LiquidSteps
from plateflow.parse.read_notes import NoteSteps
from plateflow.parse.read_patterns import (
    _CONDITIONAL,
    _DESCRIPTIVE,
    _FOR_EACH_WELL,
    _FOR_EVERY,
    _FRONTED_DESTINATION,
    _IN_A_VESSEL,
    _IN_THE_PLATE,
    _MEASURED,
    _NEGATION,
    _RECIPE_TABLE,
    _RESERVOIR_ITEM,
    _WASH_DETAIL,
    _WASH_LABEL,
    PLATE_RE,
    _inert,
    _is_title,
    _short,
    _volume_hints,
)
from plateflow.parse.read_placing import PlacingSteps
from plateflow.parse.read_plate_ops import PlateSteps
from plateflow.parse.read_settings import is_settings_label
from plateflow.parse.read_tables import TableRows
from plateflow.parse.read_washes import WashSteps
from plateflow.parse.reagents import clean_phrase, is_reagent_phrase, reagent_key
from plateflow.parse.receiving_wells import wells_as_subject
from plateflow.parse.recipients import recipient_first
from plateflow.parse.references import note_step_number, repeat_by_step, substituted_repeat
from plateflow.parse.roles import name_role
from plateflow.parse.sections import is_notes_heading, section_kind
from plateflow.parse.segment import Sentence
from plateflow.parse.soak import soak_of_last_wash
from plateflow.parse.steps import build_read
from plateflow.parse.storage_remarks import strip_storage_remark
from plateflow.parse.substitutions import substitution_pieces
from plateflow.parse.tables import key_value_sentences
from plateflow.parse.terse import terse_to_prose
from plateflow.parse.time_limit import time_limit_of_a_note
from plateflow.parse.verbs import clause_verb
from plateflow.parse.vessels import is_vessel_work
from plateflow.parse.wash_definition import note_wash_section
from plateflow.parse.wash_fills import fill_of_last_wash
from plateflow.parse.wells import lines_only
from plateflow.parse.word_order import (
    by_adding,
    continued_action,
    for_each_well,
    fronted_source_last,
    place_then_who,
    robot_prompt,
    take_then_transfer,
    verb_then_destination,
)

_PAST_START = lazy_re(r"^\s*(?:then\s+|and\s+)?(?:incubated|grown|cultured|kept|left|"
                      r"allowed|maintained|stored|placed|returned)\b", re.I)
"""A verbless past participle after a plate start in the same item: what the plate went through
before the run, not a step of it."""
_NEXT_SENTENCE = lazy_re(r"(?<=\.)\s+(?=[A-Z])")  # between two sentences of one cell or field


class SentenceReader(ClauseSteps, StepEmitter, NoteSteps, LiquidSteps, PlacingSteps,
                     LiquidOutSteps, PlateSteps, WashSteps, ImplicitSteps, TableRows):
    """Reads sentences one by one into ``ctx`` (drafts, manual steps, warnings)."""

    def __init__(self, ctx: ParseContext, vocab_clean) -> None:
        self.ctx = ctx
        self.clean = vocab_clean
        self.released_heading: str | None = None
        self.summary_lines: tuple[int, int] | None = None  # see parse.summary_sections
        self.plates = PlatePlan()  # see parse.plates: a preparation plate's sentences
        self.run_start: int | None = None  # the line a notebook's timed run starts on

    # --- entry point --------------------------------------------------------------------

    def read(self, sentence: Sentence) -> None:
        """Interpret one sentence (or table row, or key-value block) of the source."""
        ctx = self.ctx
        section = section_kind(sentence.heading)
        summary = self.summary_lines
        if summary and summary[0] <= sentence.line < summary[1] and section == "normal":
            section = "none"  # "Description" above the "Process" list tells the same run
        self.sentence = sentence
        if conditions.marks_optional(sentence.raw):
            self.optional_block = sentence.block  # "B7. (optional)" / "Read again ...": its item
            return
        if self.run_start is not None and sentence.line >= self.run_start:
            # "t=0 25 µL std into wells": a notebook's timed run is on the plate
            ctx.plate_mentioned, ctx.tube_context, self.run_start = True, False, None
        note_step_number(ctx, sentence.mark, sentence.block)
        self.seen = plate_heading(ctx, sentence.heading, section, getattr(self, "seen", None))
        note_wash_section(ctx, sentence.heading, sentence.start, sentence.raw, sentence.kind,
                          sentence.line)
        self.span = Span(line=sentence.line, start=sentence.start, end=sentence.end,
                         text=sentence.raw)
        if sentence.kind == "table":
            section = self._released(sentence, section)
            text = self._table_row(sentence, section)
            if not text:
                return
        else:
            self.flush_scheme()  # a pipetting scheme ends with its table
            self.table_header = None
            ctx.table_dispense = False
            ctx.table_columns = ctx.table_units = None
            section = self._released(sentence, section)
            if self._overview(sentence):
                return
            if RESERVOIR_WORD.search(sentence.raw) and \
                    read_deck_map_line(ctx, self.clean(sentence.raw)):
                return  # a deck map line, in any section: what each reservoir holds
            if sentence.note and section != "none":
                self._order_note(self.clean(sentence.raw), sentence)
                name_role(ctx, self.clean(sentence.raw))
            if section == "none" and not sentence.note:
                # "Cells: HeLa in a black 96-well plate" among the materials: the plate holds them
                note_plate_start(ctx, self.clean(sentence.raw), sentence.line)
                if states_a_preparation(sentence.heading, sentence.raw) or \
                        is_notes_heading(sentence.heading):
                    # "WR: A + B, made fresh"; under "Notes", what the person should know
                    self._add_manual(self.clean(sentence.raw))
            if sentence.note or section == "none":
                return
            if sentence.kind == "kv":
                for text in key_value_sentences(sentence.cells):
                    # ("Std wells: add 10 µL std. Sample wells: ...": one sentence at a time)
                    for piece in _NEXT_SENTENCE.split(self.clean(text)):
                        self._process(piece, section)
                return
            text = self.clean(sentence.raw)
            if self.plates and read_in_plates(self, text, section):
                return
            if darkness_after_incubation(ctx, text, sentence.block):
                return  # "Incubate 20 min at RT. Protect from light."
        if sentence.kind == "table":
            for piece in _NEXT_SENTENCE.split(text):
                self._process(piece, section)
            # "| TMB (in the dark) | 100 µL | 20 min |": a condition in any cell of the row
            # holds for the row's incubation, which its own piece of the row does not name
            darkness_of_the_sentence(ctx, text, sentence.start, [])
            return
        self._process(text, section)

    def _process(self, text: str, section: str) -> None:
        ctx = self.ctx
        sentence = self.sentence
        text = after_which(plain_step(one_action(strip_fronted_instrument(recipient_first(
            strip_parallel_work(strip_storage_remark(terse_to_prose(text))))))))
        # nominal steps ("Removal of X ..."), robot prompts, fronted destinations
        text = by_adding(verb_then_destination(fronted_source_last(place_then_who(
            for_each_well(robot_prompt(purpose_step(verbal_step(nominal_wash(text)))))))))
        text = continued_action(take_then_transfer(text))  # "continue to incubate", "... it"
        if not text or _inert(text):
            return
        if is_settings_label(text):  # "Reader settings requested: luminescence, ...": a note
            return self._add_manual(text)
        if name_role(self.ctx, text):  # "RD alone = blank": a role named, and perhaps a recipe
            if not self.ctx.drafts_at(sentence.start) and PREPARATION_NOTE.search(text):
                self._add_manual(text)
            return
        # "cells were seeded ... the day before": what the plate holds when the run starts
        self.start_clauses = note_plate_start(ctx, text, sentence.line,
                                               told=section == "normal")
        if self.start_clauses:
            self.start_block = sentence.block
        elif getattr(self, "start_block", None) == sentence.block and _PAST_START.match(text):
            # "... seeded the day before. Incubated overnight at 37 °C.": the plate's history
            self._add_manual(text)
            return
        if is_calculation(text):
            self._add_manual(text)  # a worked calculation: listed for the reader, no step
            return
        previous, self.previous_text = getattr(self, "previous_text", ""), text
        if len(text) >= 20 and len(previous) > len(text) and \
                previous.lower().endswith(text.lower()):  # an instruction stated twice is two
            return  # a step title repeated as its body ("Pour X, fill and add" / "Fill and add")
        for hint in _volume_hints(text):
            # "prepare 12 mL detection mix (100 µL per well)": the name follows the quantity
            name = clean_phrase(re.sub(r"^\s*(?:[A-Za-z]+\s+){1,3}(?=\d)", "", hint.group("name")))
            if name and is_reagent_phrase(name):
                ctx.volume_hints.setdefault(reagent_key(name), (float(hint.group("v")),
                                                                sentence.line))
        if RESERVOIR_WORD.search(text):  # (a reservoir line names it too)
            if read_deck_map_line(self.ctx, text):
                return
            for match in _RESERVOIR_ITEM.finditer(text):
                ctx.explicit_reservoirs.setdefault(int(match.group(1)), match.group(2).strip())
        if soak_of_last_wash(ctx, text) or fill_of_last_wash(ctx, text, sentence.block) or (
                _WASH_DETAIL.match(text) and not hand_kind(text)):  # ("..., blot it": by hand)
            return  # "Let it stand 1 min", "Fill each well with 300 µL": the last wash's
        if _DESCRIPTIVE.match(text):
            return  # "This is the step where the dye is added": a description of a step
        text = conditions.optional_item(self, sentence.block, sentence.line,  # "(optional)" /
                                        conditions.without_trailing_condition(  # "...; if ..."
                                            ctx, text, sentence.line))
        if positive := after_negation(text):
            text = positive  # "Do not pipette up and down; tap the plate side gently"
        elif _CONDITIONAL.match(text) or _NEGATION.match(text):
            if not _NEGATION.match(text) and self._conditional_reference(text, sentence):
                return
            if PLATE_RE.search(text) and find_volumes(text) and not _NEGATION.match(text):
                ctx.warn(f"line {sentence.line}: conditional or optional remark not executed: "
                         f"'{_short(text)}'")
            elif _NEGATION.match(text) and section in ("manual", "manual_tag"):
                self._add_manual(text)  # "Do not shake (foam!)": a caution for the bench work
            return
        if self._reference_remark(text, sentence):
            return  # "Set the wavelength correction to 540 nm": the reference of the read
        # (a wait before the main clause is two steps on the plate; in a preparation section
        # the sentence stays as the user wrote it)
        listed = _colon_list(text) or fronted_washes(ctx, text) or (
            section == "normal" and fronted_wait(ctx, text)) or substitution_pieces(text)
        if listed:
            # "Load 10 µL per well: water in the blank wells, standards in the standard wells"
            self.previous_text = ""  # a piece is no repeat of the sentence it came from
            for piece in listed:
                self._process(piece, section)
            return
        text = plate_label_as_object(text) or text  # "cell plate: discard": the plate's fate
        context = fronted_context(text)
        if context is not None:
            # "We usually set this up in a clear plate at RT: put ...": the preface is context
            # (the plate it names holds what follows); the instruction after it is the step
            if PLATE_RE.search(_mask_parens(context[0])):
                ctx.plate_mentioned, ctx.tube_context = True, False
            text = context[1]
        self.manual_here = self.bench_here = False
        self.manual_parts: list[str] = []
        self.plate_dispense_here = False
        # a pick-up ("Aspirate 100 µL of X from the reservoir.") serves the next dispense of
        # the same list item, even when that dispense is the next sentence
        block_pickup = getattr(self, "block_pickup", None)
        self.pickup = block_pickup[1] if block_pickup and block_pickup[0] == sentence.block \
            else None
        self.group = ""
        text = repeat_by_step(text) or text  # "Repeat the wash described in step 4."
        swapped = substituted_repeat(text)  # "Repeat steps 4-6, but add X in place of Y"
        self.substitution = swapped[1:] if swapped else None
        text = swapped[0] if swapped else text
        each = _FOR_EACH_WELL.match(text)
        if each:
            # "For each well that is used (standards and samples), pipette 200 µL of X"
            text = f"{each.group('rest').rstrip(' .')} to each well."
        group = _FOR_EVERY.match(text)
        if group:
            self.group = group.group("who")
            text = text[group.end():]
        fronted = _FRONTED_DESTINATION.match(text)
        if fronted:
            # "To each cell well, control well and standard well add 50 µL X": the verb first
            text = f"{fronted.group('verb')} {fronted.group('rest').rstrip(' .')} to " \
                   f"{fronted.group('dest').strip()}."
        text = wells_as_subject(text)  # "Rows A-D receive 100 µL X": "Add 100 µL X to rows A-D"
        text = medium_change_as_steps(text)  # "Replace the medium with 100 µL ...", "adding"
        if _IN_THE_PLATE.match(_mask_parens(text)):
            # "In a clear 96-well plate, add 10 µL ...": what follows happens in the wells
            ctx.plate_mentioned = True
            ctx.tube_context = False
        elif is_vessel_work(_mask_parens(text)) or (
                getattr(self, "vessel_block", None) == sentence.block
                and not PLATE_RE.search(_mask_parens(text))):
            self.vessel_block = sentence.block  # "cells in the T75 flask": bench work
            self._add_manual(text)
            ctx.tube_context = True
            return
        elif _IN_A_VESSEL.match(_mask_parens(text)):
            self._add_manual(text)  # "In a 15 mL falcon tube, add 245 µL oil ...": bench work
            ctx.tube_context = True
            self.recipe_rows = bool(_RECIPE_TABLE.search(text))
            return
        produced = False
        clauses = [text] if _WASH_LABEL.match(text) else plate_pronouns(_fold_wash_details(
            cycle_count_to_wash(_share_wash_object(split_clauses(text)))), PLATE_RE.search)
        clauses[1:] = [by_adding(c) for c in clauses[1:]]  # "..., and X is started by adding Y"
        self.clauses = clauses
        self.text = text
        self.title = _is_title(text, sentence)
        for clause in clauses:
            produced |= self._clause(clause, section)
        if produced:  # "37 °C 2 h, protect from light": the darkness of that incubation
            self.manual_parts = darkness_of_the_sentence(ctx, text, sentence.start,
                                                         self.manual_parts)
            self.manual_here = self.manual_here and bool(self.manual_parts)
        if self.manual_here or self.bench_here:
            # a sentence that mixes plate work and preparation lists only the preparation
            self._add_manual("; ".join(self.manual_parts) if produced else text)
        # "prepare the mix according to the table below": the verbless rows that follow are
        # its recipe, not plate work
        self.recipe_rows = bool(self.manual_here and not produced and _RECIPE_TABLE.search(
            text)) or (getattr(self, "recipe_rows", False) and clause_verb(text) is None)
        if not any(isinstance(d.step, ReadStep) for d in ctx.drafts_at(sentence.start)) \
                and ctx.plate_phase:
            measured = _MEASURED.search(text)
            if measured and find_wavelengths(measured.group(0)):
                # "... measured at 540 nm", "... followed at 412 nm (25 °C)": and the rest
                step, named = build_read(text[measured.start():])
                self._emit(step, measured.group(0), mode_named=named)
                produced = True
        mix_after_dispense(ctx, text, sentence.start)
        if produced:
            shaking_of_the_sentence(ctx, text, sentence.start)
            lines_only([d.step.target for d in ctx.drafts_at(sentence.start)  # "rows B-G only"
                        if isinstance(getattr(d.step, "target", None), list)], text, ctx.grid)
            plan_cues_of_the_sentence(ctx, text, sentence.start)
        if not produced and time_limit_of_a_note(ctx, text):
            return  # "The first read must start within 1 min of ...": kept on that read
        if not produced and not self.start_clauses:  # a start's volume is the plate's own
            self._late_volume(text, sentence)
        if not produced and not self.manual_here and not self.start_clauses:
            self._verbless(text, section)
        temps = find_temperatures(text)
        if temps:  # "The heat block is set to 37 °C." holds for the waits of the same item
            self.block_temperature = (sentence.block, temps[0].value)
        if PLATE_RE.search(_mask_parens(text)) and not self.manual_here:
            ctx.tube_context = False
            ctx.plate_mentioned = True
        elif self.manual_here and ctx.tube_context:
            ctx.plate_mentioned = False
