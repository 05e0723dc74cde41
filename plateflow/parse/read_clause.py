"""One clause of a sentence into a step: the verb, its object and the context decide.

Part of the sentence reader (:class:`~plateflow.parse.sentence_reader.SentenceReader`,
which splits a sentence into clauses and hands each here).  A clause's leading
subordinate ("After blocking, ..."), its label ("Substrate: add ...") and its verb are
read first; verbs whose meaning depends on their object ("use", "set", "run", "cool",
"take", "continue") are settled here, every other verb goes to the handler of its action
(``_do_dispense``, ``_do_wash``, ... in the other parts of the reader) or becomes a
manual step.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep, HandStep, TransferStep
from plateflow.parse.clauses import _mask_parens, is_base_verb_start, split_clauses
from plateflow.parse.fronted_clauses import split_fronted, titled_note
from plateflow.parse.fronted_places import without_fronted_place
from plateflow.parse.hand_steps import (
    hand_tail,
    instruction_of,
    is_hand_clause,
    join_hand,
    whole_sentence,
)
from plateflow.parse.labware import is_labware, strip_fronted_instrument
from plateflow.parse.lazy import lazy_re
from plateflow.parse.nominal_steps import names_a_step
from plateflow.parse.plate_start import read_start
from plateflow.parse.prepared_subject import note_prepared_subject, passive_bench_verb
from plateflow.parse.quantities import (
    find_durations,
    find_repeats,
    find_temperatures,
    find_volumes,
    find_wavelengths,
)
from plateflow.parse.quench import quench_before_substrate
from plateflow.parse.read_cycles import is_passive_read, is_reading_object
from plateflow.parse.read_patterns import (
    _DOWN_THE_PLATE,
    _INCUBATE_PLACE,
    _LABEL,
    _PLATE_INTO_READER,
    _PRIOR_WORK,
    _TUBE_RE,
    _WASH_DETAIL,
    _WASH_LABEL,
    PLATE_RE,
    use_purpose,
)
from plateflow.parse.reagents import clean_phrase, is_reagent_phrase
from plateflow.parse.sequence_words import strip_leading_adverbs
from plateflow.parse.serial_dilution import (
    NOT_SERIES_VERBS,
    ONWARD,
    WELL_TO_WELL,
    serial_frame,
)
from plateflow.parse.soak import soak_of_last_wash
from plateflow.parse.started_steps import started_read
from plateflow.parse.steps import SHAKING, build_incubate, build_shake, build_transfer
from plateflow.parse.verbs import ACTIONS, MANUAL_VERBS, clause_verb
from plateflow.parse.washer_programs import RUN_VERBS as WASHER_RUN_VERBS
from plateflow.parse.washer_programs import (
    names_washer_program,
    program_name,
    starts_washer_program,
)
from plateflow.parse.well_totals import is_final_volume

_BARE_WAIT = lazy_re(r"^\s*(?:(?:for\s+)?(?:about\s+|approx\.?\s+|~\s*)?\d|for\b|at\b|"
                        r"down\b|briefly\b|to\b|(?:in|on)\s+(?:the\s+|a\s+)?(?:thermo\s*cycler|"
                        r"pcr\s+(?:machine|cycler)|heat(?:ing)?\s+block|thermo\s*mixer|"
                        r"heater[\s-]shaker|incubator|oven|(?:lab\s+)?bench(?:top)?)\b)", re.I)
"""A cool/warm verb followed straight by its time, place or goal ("heat in the thermocycler
at 95 °C for 5 min", "equilibrate to room temperature, 15 min", "equilibrate on bench, RT,
15 min"): the plate, named by no one."""


_PLATE_WAIT_VERBS = frozenset({"cool", "warm", "prewarm", "pre-warm", "equilibrate", "heat"})
"""Verbs that bring a named plate to a temperature: the plate waits (else bench work)."""
_RUN_PROGRAM = lazy_re(r"^\s*(?:the\s+)?(?:[\w-]+\s+){0,2}?(?:program(?:me)?|protocol|method|"
                       r"script|routine)\b[^:]{0,40}:\s*(?P<rest>\S.*)$", re.I | re.S)
"""A program run and, after a colon, what it does ("run protocol X: injector 1 adds ...")."""
_TIME_FIRST = lazy_re(r"^\s*(?:for\s+)?(?:about\s+|~\s*)?\d[\d.,]*\s*(?:-\s*\d+\s*)?"
                      r"(?:s|secs?|min|mins|minutes?|h|hrs?|hours?)\b", re.I)
_IN_WELL_VERBS = frozenset({"lyse", "digest", "permeabilize", "permeabilise"})
"""Verbs of what happens in the wells while the plate waits, with a time: an incubation."""


_LATCH = lazy_re(r"^\s*(?:close|open|engage|disengage|lock|unlock)\s+(?:the\s+)?(?:labware\s+)?"
                 r"latch(?:es)?\b[\s,;]*(?:(?:and\s+)?then\b[\s,]*)?", re.I)
"""A module's latch opened or closed before its setting: deck handling, no step."""


_SOURCE_PLACE = lazy_re(r"\s*\((?:from\s+)?(?:the\s+)?(?:tube|reservoir|trough|slot|rack|"
                        r"source|position)\b[^()]*\)", re.I)
"""Where a run sheet's liquid stands, in brackets: "(tube A1)", "(reservoir column 2)"."""


_IT_START = lazy_re(r"^\s*it\b", re.I)
_PLATE_OBJECT = lazy_re(r"^\s*(?:the\s+(?:micro)?plates?|(?:micro)?plates?|the\s+wells)\b", re.I)
"""The plate as what a wait verb holds: "leave the plate 30 min", "The plates were kept ..."."""
_DO_AGAIN = lazy_re(r"^\s*(?:this|these|that|it|the\s+(?:above|same|previous|last|whole)\b|"
                    r"steps?\s*#?\d)", re.I)
"""The object of "do this 3 times", "perform steps 2-4 twice": a repeat of steps written."""
_JUMP_BACK = lazy_re(r"^\s*(?:back\s+)?to\s+steps?\s*#?\s*\d", re.I)
"""The object of "go to step #3", "go back to step 5", "return to steps 4-6": a protocol that
loops back runs those steps again (the protocols.io way of writing a repeated wash)."""


_GOES_INTO = lazy_re(r"\s*(?:back\s+)?(?:in|into)\s+", re.I)
"""Where the plate goes ("it goes back into the incubator"): a place to wait in follows."""


_FRONTED_AIM = lazy_re(r"^\s*(?:for|as)\s+[^,;]{2,60},\s+(?=\d|the\b|an?\b)", re.I)
"""A purpose before a passive subject ("For specificity controls, 1 µL of X was added"): what
the liquid is for, no part of its name."""


class ClauseSteps:
    """The clause part of the sentence reader: a mixin that uses the reader's ``ctx``,
    ``sentence``, ``text`` and the step handlers of the other parts."""

    bench_here = False  # the sentence states bench work in the passive (set per sentence)

    def _placed_read(self, clause: str, obj: str, reagent_text: str, section: str) -> bool:
        """A read said by putting the plate into the reader ("Place the plate in the reader"):
        flagged, so that a read the text says after the plate's waits there stands for it
        (read_passes.drop_placements)."""
        before = len(self.ctx.drafts)
        done = self._do_read("read", clause, obj, reagent_text, section)
        for draft in self.ctx.drafts[before:]:
            draft.placement = True
        return bool(done)

    def _clause(self, clause: str, section: str) -> bool:
        """Interpret one clause; True when it produced an instrument step."""
        ctx = self.ctx
        cut = hand_tail(clause)
        if cut and clause_verb(clause[:cut]) is not None and is_hand_clause(
                ctx, clause[cut:], self.text, self.sentence.start):
            # "Wash 5x with 300 µL; after the last wash tap the plate dry": the wash, then
            # the hand step
            head = re.sub(r"(?:\s+(?:and|then))+\s*$", "", clause[:cut].strip(" ,;"))
            produced = self._clause(head, section)
            return self._clause(clause[cut:], section) or produced
        if is_hand_clause(ctx, clause, self.text, self.sentence.start):
            # "invert the plate and blot it", "spin the plate": the robot pauses for it
            raw = self.span.text if whole_sentence(getattr(self, "clauses", [])) else ""
            if not join_hand(ctx, clause, self.sentence.start, raw):
                said = instruction_of(raw or clause)
                self._emit(HandStep(instruction=said), clause)
            return True
        if _WASH_DETAIL.match(clause) or soak_of_last_wash(ctx, clause):
            return False
        prefix, clause = split_fronted(clause)
        label = _LABEL.match(clause) if ":" in clause else None  # (its colon first)
        note = titled_note(clause, label, self.sentence.raw) if label else None
        if note is not None:
            clause, label = note, None  # "Detect: 20 uL X, 1 h RT", "Samples: 20 uL ..."
        if label and is_labware(label.group("label")) and not _WASH_LABEL.match(clause):
            # "Left pipette: 100 µL X into columns 1-12", "Heater-Shaker: close latch, 25 °C,
            # 500 rpm, 90 min": the instrument that does it is context, the rest is the step
            clause = _SOURCE_PLACE.sub("", _LATCH.sub("", clause[label.end():], count=1))
            if not clause.strip(" .,;"):
                return False
            said = clause_verb(clause) if re.search(r"washer|wash\s+station", label.group(
                "label"), re.I) else False
            if said is None:
                # "Plate washer: 3 x 300 µL PBST", "Washer: 4 cycles, 350 µL": the washer's run
                return self._do_wash("wash", f"Wash {clause.strip()}", clause, clause, section)
            if said and said.lemma in WASHER_RUN_VERBS:
                return self._washer_run(clause, section)  # "Washer: program W4x300 (4 x 300 µl)"
        elif label and is_base_verb_start(after := strip_fronted_instrument(
                clause[label.end():])) and not _WASH_LABEL.match(clause):
            # ("Serial dilution: with the multichannel take ...": the tool is context)
            name = clean_phrase(label.group("label"))
            if name and not clause_verb(label.group("label")) and not re.match(
                    r"(?:step|part|day|stage|phase)\b", name, re.I) and not names_a_step(name):
                ctx.subject = name  # ("Serial dilution: take ..." names the step, no liquid)
            clause = after
        elif label and (said := clause_verb(after := clause[label.end():])) is not None and \
                said.form == "subject" and said.start < 40:
            clause = after  # "Column 12 is the blank: the pod adds 20 µL ...": the pod's step
        hit = clause_verb(clause)
        last = ctx.drafts[-1] if ctx.drafts else None
        if last is not None and isinstance(last.step, TransferStep) and (
                hit is None or hit.lemma not in {"continue", "repeat"}) and \
                (onward := ONWARD.search(clause)):
            # "mix, then from B to C, and so on down to row G": the chain goes on (from the
            # onward words: "mix 3 times" before them counts no steps)
            return self._continue_serial(last, clause[onward.start():])
        start = read_start(clause, ctx.grid) if self.start_clauses else None
        if start is not None and start.holds_liquid():
            # "the plate already holds cells in 100 µL medium": the plate start ([2] lists
            # it), no step; work done before the protocol stays listed as before
            if hit is not None and hit.form == "passive" and _PRIOR_WORK.search(clause):
                self._manual_clause(hit.lemma, clause[hit.end:], clause)
            return False
        if start is not None and start.how == "coated" and (
                (hit is None and _PRIOR_WORK.search(clause))
                or (hit is not None and hit.form == "passive" and not find_volumes(clause))):
            # (also "The plate is coated with goat anti-mouse IgG": the kit's plate, no step)
            # "Plate coated yesterday (cap Ab 2 ug/ml, 100 ul/w)": how the plate came, no step
            return False
        if hit is None:
            note_prepared_subject(ctx, clause)  # "X is made in tubes": what "that" adds next
            if (ctx.wash_programs and (program_name(clause) or "").lower() in ctx.wash_programs
                    ) or starts_washer_program(clause):
                # "HydroFlex program "W4x300"" again; "Start the washer program WASH4"
                return self._washer_run(clause, section)
            if (started := started_read(clause, last)) is not None:
                return self._clause(started, section)  # "Start the read within 2 min of X"
            if self._implicit(clause, section):
                return True
            bench = passive_bench_verb(clause)
            if bench is not None:
                # "DTNB was dissolved in buffer A": listed as bench work in the text's words
                # and no more (not manual_here: its vessel or liquid says nothing of the plate
                # steps after it, as a statement it was dropped before)
                if not self.manual_here and not self.bench_here:
                    self.manual_verb = bench
                self.bench_here = True
                if clause not in self.manual_parts:
                    self.manual_parts.append(clause)
            return False
        verb = hit.lemma
        obj = clause[hit.end:]
        reagent_text = hit.subject if hit.form == "passive" else obj
        if hit.form == "passive":
            # "Next the conjugate is added": the sequence word is no part of the liquid's name
            reagent_text = without_fronted_place(strip_leading_adverbs(_FRONTED_AIM.sub(
                "", re.sub(r"^\s*after\s+that\s*,?\s+", "", reagent_text, flags=re.I))))
            # ("Into columns 3-24, 10 uL X was ...": the place is no part of the name either)
        if hit.form == "passive" and _PRIOR_WORK.search(clause):
            # "The cells were seeded ... the day before": work done before this protocol
            self._manual_clause(verb, obj, clause)
            return False
        first_list = getattr(self, "first_list_block", None)
        if hit.form == "passive" and re.match(r"(?:is|are)\b", clause[len(hit.subject):].strip()
                                                   or "", re.I) \
                and self.sentence.kind == "para" and first_list is not None \
                and self.sentence.block < first_list:
            # "Enzyme conjugated antibody is added to wells and ...": the principle paragraph
            # above a numbered procedure describes the assay; the list below is the protocol
            return False
        full = f"{prefix} {clause}".strip()
        pronoun = _IT_START.match(obj) and (
            self.plate_dispense_here or PLATE_RE.search(self.text))
        if verb in {"store", "set", "keep", "leave", "hold", "stand"} and ctx.plate_phase and (
                pronoun or _PLATE_OBJECT.match(obj) or (
                    # "The plates were kept at RT for 15 min": the plate is the subject, or
                    # the subject of the clause before ("... taken out and kept at RT")
                    hit.form == "passive" and (_PLATE_OBJECT.match(reagent_text) or (
                        not reagent_text.strip() and PLATE_RE.search(self.text))))
        ) and not re.search(r"\bice\b", obj, re.I) and (
                find_durations(obj) or find_temperatures(obj)):
            self._emit(build_incubate(full), full)
            return True
        if verb == "go" and ctx.plate_phase and (into := _GOES_INTO.match(obj)) and \
                _INCUBATE_PLACE.match(obj[into.end():]) and find_durations(obj):
            # "Lid on, and it goes in the incubator at 35 °C for 16-20 h": the plate waits there
            self._emit(build_incubate(full), full)
            return True
        if verb in {"keep", "hold"} and ctx.plate_phase and ctx.drafts and not \
                ctx.tube_context and _BARE_WAIT.match(obj) and find_durations(obj) and \
                find_temperatures(obj) and not re.search(r"\bice\b", obj, re.I) and \
                not _TUBE_RE.search(obj):
            # "cool to 4 °C and keep at 4 °C for 2 min" after plate work: the plate is kept
            self._emit(build_incubate(full), full)
            return True
        if verb in {"draw", "take"} and ctx.plate_phase and find_volumes(obj) and \
                WELL_TO_WELL.search(obj):
            # "Take 50 µL from row A into row B": from wells to wells, a transfer
            return self._do_transfer("transfer", full, obj, reagent_text, section)
        if verb in {"draw", "take"} and ctx.plate_phase and find_volumes(obj) and re.search(
                r"\b(?:from|out\s+of)\s+(?:the\s+)?(?:wells?|rows?|columns?|[A-P]\d)", obj,
                re.I) and re.search(r"\bdiscard", self.text, re.I):
            # "Draw 100 µL from row F and discard it": an aspiration to waste
            return self._do_remove("aspirate", full, obj, reagent_text, section)
        if verb == "use":
            purpose = use_purpose(obj)
            if purpose and is_base_verb_start(purpose):
                # "Use a multichannel pipette to add 100 µL ...": the purpose is the step
                return self._clause(purpose, section)
            if any(v.per == "well" and not is_final_volume(obj, v) for v in find_volumes(obj)) \
                    and not _TUBE_RE.search(obj):  # (not "a plate with a 200 µL working volume")
                # colloquial "I use pNPP, 100 µl a well": a dispense of what is used
                return self._do_dispense("add", full, obj, obj, section)
            if find_wavelengths(obj) and re.search(r"wavelength|filter", obj, re.I) and not \
                    re.search(r"reference|background|correction|blank", obj, re.I):
                return self._do_read("read", full, obj, obj, section)  # "use a 480 nm filter"
        if verb in {"set", "adjust"} and find_wavelengths(obj) and re.search(
                r"reader|wavelength|filter", obj, re.I):
            return self._do_read("read", full, obj, obj, section)  # "set the reader to 450 nm"
        program = _RUN_PROGRAM.match(obj) if verb in WASHER_RUN_VERBS else None
        if program and not names_washer_program(obj):
            # "run protocol "LUC-INJ-100": injector 1 dispenses 100 µL ..., integration 10 s":
            # what the program does, after its colon, are the steps
            produced = False
            for piece in split_clauses(program.group("rest")):
                produced |= self._clause(piece, section)
            return produced
        if verb in WASHER_RUN_VERBS and ((program_name(obj) or "").lower() in ctx.wash_programs
                                         or (not (verb == "program" and hit.form == "subject")
                                             and (names_washer_program(obj) or
                                                  names_washer_program(clause[:hit.start])))):
            # "run wash program "W4x300" (4 cycles)", "the washer runs program 12", "program
            # W4x300" again
            return self._washer_run(obj, section)
        if verb in {"run", "load", "insert", "put", "place"} and _PLATE_INTO_READER.match(obj):
            return self._placed_read(full, obj, obj, section)  # "run the plate on a reader"
        series = serial_frame(full, ctx.drafts) if ctx.plate_phase and verb not in \
            NOT_SERIES_VERBS else None
        if series is not None:
            # "Perform a 2-fold serial dilution from row A to row G": one chained transfer
            self._emit(series, full)
            return True
        if verb in {"dilute", "serially"} and ctx.plate_phase and _DOWN_THE_PLATE.search(obj):
            # "Dilute samples down rows", "Serially dilute down the plate": in-plate series
            last = next((d.step.reagent for d in reversed(ctx.drafts)
                         if isinstance(d.step, DispenseStep)), "")
            name = clean_phrase(_DOWN_THE_PLATE.split(obj)[0])
            step = build_transfer(full, name if name and is_reagent_phrase(name) else last,
                                  grid=ctx.grid)
            self._emit(step, full)
            return True
        if verb == "resuspend" and ctx.plate_phase and SHAKING.search(obj) and not re.search(
                r"tubes?|vials?|flasks?|falcons?|eppendorfs?|bottles?", obj, re.I) and \
                find_durations(obj) and not ctx.tube_context:
            # "resuspend the beads on a plate shaker for 5 min": the plate is shaken
            self._emit(build_shake(full, resuspend=True), full)
            return True
        if verb in _PLATE_WAIT_VERBS and ctx.plate_phase and (re.match(
                r"^\s*(?:the\s+)?(?:micro)?plates?\b", obj, re.I) or (
                _BARE_WAIT.match(obj) and find_durations(obj) and not _TUBE_RE.search(obj))) and (
                ctx.drafts or not ctx.plate_start):  # a prepared plate's, before any step: bench
            # "Cool plate to RT", "Cool 10 min at room temp." after plate work: the plate
            # waits there (no vessel named: the plate is what cools)
            return self._do_incubate("incubate", full, obj, reagent_text, section)
        if verb in _IN_WELL_VERBS and ctx.plate_phase and not ctx.tube_context and \
                find_durations(full) and not _TUBE_RE.search(_mask_parens(full)):
            # "Lyse on the orbital shaker at 400 rpm for 15 min", "let the cells lyse for 10
            # min": what the wells do while the plate waits (in a tube it stays bench work)
            return self._do_incubate("incubate", full, obj, reagent_text, section)
        if ctx.plate_phase and ACTIONS.get(verb) == "dispense" and hit.form != "passive" and \
                _TIME_FIRST.match(obj) and not find_volumes(obj):
            # "Load 30 min, 37C, 5% CO2", "Load for 45 min at 37 °C": a dye loading's wait in
            # the wells (the liquid went in before), no new liquid ("TMB (100 µL) was added
            # for 15 min": a passive's liquid is its subject)
            return self._do_incubate("incubate", full, obj, reagent_text, section)
        if verb in {"culture", "grow"} and ctx.plate_phase and (
                re.search(r"\bfor\b", obj, re.I) or find_durations(obj)) \
                and not _TUBE_RE.search(obj):
            # "Culture cells for the desired exposure period": the plate waits in the incubator
            return self._do_incubate("incubate", full, obj, reagent_text, section)
        if is_passive_read(hit.subject, verb) if hit.form == "passive" else \
                is_reading_object(obj, verb):
            return self._do_read("read", full, obj, full, section)  # "readings are taken at"
        if verb == "take" and hit.form == "subject" and re.match(r"\s*it\b", clause, re.I):
            return self._do_take(verb, full, obj, reagent_text, section)  # "it takes 15-45 min"
        if verb == "continue" and ctx.drafts and isinstance(ctx.drafts[-1].step, TransferStep):
            return self._continue_serial(ctx.drafts[-1], full)  # "continue this 5 times"
        if verb in {"go", "return", "proceed"} and _JUMP_BACK.match(obj):
            return self._do_repeat("repeat", full, obj, reagent_text, section)
        if verb in {"do", "perform"} and _DO_AGAIN.match(obj) and find_repeats(obj):
            return self._do_repeat(verb, full, obj, reagent_text, section)  # "do this 3 times"
        if verb in MANUAL_VERBS or verb not in ACTIONS:
            if verb in {"centrifuge", "spin"} and ctx.plate_phase and ctx.drafts and (
                    PLATE_RE.search(_mask_parens(full)) or not (
                        ctx.tube_context or _TUBE_RE.search(_mask_parens(full))
                        or (self.manual_here and self._making_sentence()))):
                # "Spin the plate 1 min at 500 x g" between plate steps: the person's work in
                # the middle of the run, which the robot does not stop for - said, not dropped
                ctx.warn(f"line {self.sentence.line}: '{full.strip()}' spins the plate by "
                         "hand in the middle of the run; the robot does not stop for it: "
                         "pause the robot there, or leave the spin out")
            self._manual_clause(verb, obj, full)
            return False
        action = ACTIONS[verb]
        if quench_before_substrate(verb, ctx.drafts):
            action = "dispense"  # "Quench: 100 µL 1% H2O2, 20 min RT": a treatment, no stop
        if section == "manual_tag" or (section == "manual"
                                       and not PLATE_RE.search(_mask_parens(full))):
            self._manual_clause(verb, obj, full)
            return False
        handler = getattr(self, f"_do_{action}", None)
        if handler is None:
            self._manual_clause(verb, obj, full)
            return False
        return bool(handler(verb, full, obj, reagent_text, section))
