"""Clauses that act on the plate without adding liquid: one part of the sentence reader
(:class:`~plateflow.parse.sentence_reader.SentenceReader`).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    LidStep,
    TransferStep,
    WashStep,
)
from plateflow.model.quantities import resolve
from plateflow.parse.clauses import (
    _mask_parens,
)
from plateflow.parse.context import Draft
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.mixing import pipette_mixing
from plateflow.parse.quantities import (
    find_durations,
    find_repeats,
    find_temperatures,
    find_volumes,
    find_wavelengths,
)
from plateflow.parse.read_cycles import (
    ReadCycle,
    cycle_context,
    cycle_steps,
    read_cycle,
)
from plateflow.parse.read_patterns import (
    _INCUBATE_PLACE,
    _INSTRUMENT_TIME,
    _LID_WORDS,
    _LIQUIDS_TOGETHER,
    _ORDER_NOTE,
    _READ_CUES,
    _READER_PROGRAM,
    _REAGENT_HEAD,
    _TIME_OF_A_TASK,
    _TUBE_CUES,
    _TUBE_RE,
    PLATE_RE,
    _short,
)
from plateflow.parse.read_settings import apply_settings
from plateflow.parse.reader_temperature import reader_temperature
from plateflow.parse.reagents import (
    clean_phrase,
    reagent_key,
)
from plateflow.parse.robot_pause import is_plain_wait, pause_purpose
from plateflow.parse.steps import (
    SHAKING,
    build_incubate,
    build_read,
    build_shake,
    extend_serial,
)
from plateflow.parse.verbs import ACTIONS, clause_verb
from plateflow.parse.visual_reads import reads_by_eye
from plateflow.parse.wait_steps import LID_FILM
from plateflow.parse.wells import line_wells
from plateflow.parse.word_order import (
    incubated_liquid,
    wait_before,
)

_WITH_VOLUME = lazy_re(r"^\s*(?:with|using|by\s+adding)\s+", re.I)
"""A detection verb's liquid ("detected with 20 µL substrate"): added and waited, as develop."""
_TO_DISSOLVE = lazy_re(r"\bto\s+(?:dissolve|solubili[sz]e|resuspend|re-suspend|homogeni[sz]e|"
                       r"disperse|mix\s+(?:the\s+)?(?:contents|wells|solution|reagents?))\b", re.I)
"""A shake whose purpose is to dissolve or mix: a mix of the wells, not an incubation."""
_THEN_WAIT = lazy_re(r",?\s+(?:and\s+)?then\s+(?=\d[\d.]*\s*(?:s|sec\w*|min\w*|h|hrs?|hours?)\b)",
                     re.I)
"""A bare time after a shake ("shake 1 min, then 30 min at RT"): a wait after the shake."""
_LETTER_STEPS = lazy_re(r"\b([A-P])\s*(?:to|->|→|into)\s*([A-P])\b(?!\d)")
"""One step of a serial chain named by its rows: "B to C", "C->D"."""

_INSTRUMENT_WARMS = lazy_re(
    r"^\s*(?:for|until)\s+(?:the\s+)?(?:(?:plate\s+)?reader|lamp|bulb|instrument|machine|"
    r"computer|software|robot|washer|incubator|heat(?:er|ing)\s+block|thermo\s*cycler|oven|"
    r"water\s+bath|module)s?\b[^.;]{0,25}?\b(?:warm|heat|start|boot|initiali[sz]|ready|reach|"
    r"come\s+up|stabili[sz]|open|finish)", re.I)
"""The object of "wait for the lamp to warm up", "wait until the reader is ready": the
instrument gets ready, the plate does not wait."""
_MAKING_VERBS = frozenset({"reconstitute", "dissolve", "thaw", "resuspend", "vortex"})
"""Verbs of making a liquid at the bench: a wait in their sentence is part of it (not a
spin: "Centrifuge the plate 1 min, then incubate 30 min" spins the plate; a tube spin makes
the sentence tube work by its tube word)."""
_MAKING_VERBS_WEAK = frozenset({"dilute", "prepare", "make", "combine"})
"""Verbs that make a liquid at the bench when the sentence says so (a tube, millilitres)."""
_SEALING_STRIP = lazy_re(rf"\b{LID_FILM}\b", re.I)
"""A lid named as a strip or tape ("an adhesive strip", "a sealing strip")."""


class PlateSteps:
    """Clauses that act on the plate without adding liquid: incubate, keep, allow, pause,
    agitate, mix, shake, read, record, take, cover, uncover (wash and repeat: read_washes).
    A mixin of the sentence reader; it uses the reader's ``ctx``, ``span``, ``sentence`` and
    its clause helpers.
    """

    # --- wait, mix ----------------------------------------------------------------------------

    def _making_sentence(self) -> bool:
        """The sentence began by making a liquid at the bench: a verb that only ever does
        ("reconstitute", "thaw", "vortex"), or one that may ("dilute", "prepare") with a
        tube or a bench volume (1 mL or more) in the sentence."""
        verb = getattr(self, "manual_verb", "")
        if verb in _MAKING_VERBS:
            return True
        if verb not in _MAKING_VERBS_WEAK:
            return False
        masked = _mask_parens(self.text)
        return bool(_TUBE_RE.search(masked)) or any(
            (resolve(v.value) or 0) >= 1000 for v in find_volumes(masked))

    def _do_incubate(self, verb, clause, obj, reagent_text, section) -> bool:
        liquid = incubated_liquid(obj) if verb == "incubate" else None
        if liquid:  # "Incubate 100 µL of antigen in each well overnight": added, then a wait
            return self._do_dispense("add", clause, obj, liquid, section)
        inside = re.match(r"^\s*(?:the\s+(?:micro)?plates?\s+|wells\s+)?(?:in|with)\s+(.+)$",
                          obj, re.I)
        if inside and verb == "incubate" and not _INCUBATE_PLACE.match(inside.group(1)) and (
                _REAGENT_HEAD.search(inside.group(1)) or find_volumes(inside.group(1))) and not \
                SHAKING.match(inside.group(1)) and not re.match(
                    r"(?:gentle|constant|continuous|moderate|vigorous)\b", inside.group(1), re.I):
            return self._do_dispense(verb, clause, obj, reagent_text, section,
                                     kind="incubate_in")
        if verb == "incubate" and _LIQUIDS_TOGETHER.match(obj):
            # "Incubate the samples and standards with the conjugate": a pre-mix in tubes
            self._manual_clause(verb, obj, clause)
            return False
        if verb in {"leave", "stand", "wait", "keep"} and not (
                find_durations(clause) or find_temperatures(clause)):
            return False
        if verb == "wait" and _INSTRUMENT_WARMS.match(obj):
            return False  # "wait for the bulb to warm up (3 min)": no wait of the plate
        if verb == "keep" and not PLATE_RE.search(clause) and not (
                re.match(r"^\s*it\b", obj, re.I) and self.plate_dispense_here):
            self._manual_clause(verb, obj, clause)
            return False
        if not self._on_plate(clause) or (
                self.manual_here and not self.plate_dispense_here
                and not PLATE_RE.search(_mask_parens(clause)) and self._making_sentence()):
            # ("Reconstitute the standard with 1 mL diluent, wait 15 min, then dilute it in
            # tubes": a wait inside the preparation the sentence began is the bench's)
            self._manual_clause(verb, obj, clause)
            return False
        order = _ORDER_NOTE.search(self.text)
        if order and self._dispensed(order.group("what")):
            # "incubate 15 min BEFORE adding the stop solution" written after that addition:
            # the wait goes where the text orders it (see apply_order_notes)
            self.ctx.order_notes.append((build_incubate(clause), clean_phrase(order.group("what")),
                                         self.span))
            return True
        self._emit(build_incubate(clause), clause)
        return True

    def _dispensed(self, what: str) -> bool:
        """True when a liquid named ``what`` was already added to the plate."""
        key = reagent_key(clean_phrase(what))
        return bool(key) and any(
            isinstance(d.step, DispenseStep) and (key in reagent_key(d.step.reagent)
                                                 or reagent_key(d.step.reagent) in key)
            for d in self.ctx.drafts)

    def _do_keep(self, verb, clause, obj, reagent_text, section) -> bool:
        return self._do_incubate(verb, clause, obj, reagent_text, section)

    def _do_allow(self, verb, clause, obj, reagent_text, section) -> bool:
        if re.search(r"\b(?:reagents?|components?|kit|buffers?|solutions?|samples?|standards?|"
                     r"everything|all)\b[^.]{0,40}\bto\s+(?:reach|come|warm|equilibrate|thaw|"
                     r"stand\s+at\s+room)", obj, re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if re_compile(r"\b(?:to\s+)?(?:develop|stand|incubate|react|sit|proceed|settle|dry|"
                      r"air[- ]dry|solubili[sz]e|dissolve|stain|bind|adhere|attach|lyse|"
                      r"digest)\b", re.I).search(obj) \
                or re.match(r"^\s*(?:(?:the\s+)?(?:micro)?plates?\s+(?:to\s+)?|to\s+)"
                            r"(?:cool|warm|equilibrate|come|return)", obj, re.I):
        # ("allow the plate to cool", and with no object: "Plates were allowed to equilibrate
        # to room temperature", "allow to cool for 5 min" after a heating step)
            return self._do_incubate("incubate", clause, obj, reagent_text, section)
        self._manual_clause(verb, obj, clause)
        return False

    def _do_pause(self, verb, clause, obj, reagent_text, section) -> bool:
        """ "The robot pauses 35 min for the user to incubate the plate": the purpose is the step.

        Removing leftover liquid during a pause right after a wash is the wash's blotting.
        """
        purpose = pause_purpose(obj)
        if purpose is None:
            if is_plain_wait(obj) and find_durations(obj) and self.ctx.plate_phase:
                return self._do_incubate("incubate", clause, obj, reagent_text, section)
            return False
        what, when = purpose
        hit = clause_verb(what)
        last = self.ctx.drafts[-1].step if self.ctx.drafts else None
        if hit is None or (isinstance(last, WashStep) and ACTIONS.get(hit.lemma) in {
                "remove", "tap"}):
            return False
        return self._clause(f"{what} {when}".strip(), section)

    def _do_agitate(self, verb, clause, obj, reagent_text, section) -> bool:
        return self._do_shake(verb, clause, obj, reagent_text, section)

    def _continue_serial(self, draft: Draft, clause: str) -> bool:
        """ "Repeat/continue this procedure 5 times" after an in-plate transfer."""
        hits = find_repeats(clause)
        times = int(resolve(hits[0].value) or 0) if hits else 0
        goal = re.search(
            r"\b(?:to|through|until)\s+(?P<line>(?:the\s+)?(?:columns?|rows?|wells?)\b.*|"
            r"[A-P]\d{1,2}\b)", clause, re.I)  # ("and so on down to G1": the last well)
        through = line_wells(goal.group("line")) if goal else []
        pairs = _LETTER_STEPS.findall(clause)
        if not goal and pairs:
            # "continue B to C, C to D and E to F": the rows named last is where it ends
            through = line_wells(f"row {max(b for _, b in pairs).upper()}")
        step = draft.step
        if not times and through and step.targets:
            # "continue to column 11": as many steps as it takes to reach that line
            # (the direction is that of one pair: A1->B1 is down, whatever the width)
            last, goal = step.targets[-1], through[-1]
            first, second = step.sources[0], step.targets[0]
            rows, columns = ord(second[0]) - ord(first[0]), int(second[1:]) - int(first[1:])
            span = (int(goal[1:]) - int(last[1:])) if columns else (ord(goal[0]) - ord(last[0]))
            times = max(0, span // (columns or rows or 1))
        if times and extend_serial(step, times):
            step.warnings = [w for w in step.warnings if not w.startswith("the source and target")]
            return False
        step.warnings.append(f"the serial dilution goes on ('{_short(clause)}'); list the "
                             "source and target wells of every step")
        return False

    def _do_mix(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if re.search(r"pipett\w*\s+up\s+and\s+down|\bby\s+(?:repeated\s+|repeat\s+|gentle\s+)?"
                     r"(?:pipett\w*|aspiration|aspirating|drawing)", low):
            return False  # mixing by pipetting belongs to the dispense or transfer
        last = self.ctx.drafts[-1] if self.ctx.drafts else None
        if pipette_mixing(clause) and last is not None and isinstance(
                last.step, DispenseStep | TransferStep) and \
                last.span.line >= self.sentence.line - 1:
            return False  # "..., mix 3x" / "Mix 5 times." after an addition: its pipette mixing
        if _TUBE_CUES.search(low) or _TUBE_RE.search(_mask_parens(low)) or "pipetting" in low \
                or re.search(r"\b\d+\s*:\s*\d+\b|\bratio\b", low):
            self._manual_clause(verb, obj, clause)  # "mix at a 1:1 ratio with the conjugate"
            return False
        if last is not None and isinstance(last.step, DispenseStep) and \
                last.span.line >= self.sentence.line - 3 and not re.search(r"\b(?:tubes?|vials?)\b",
                                                                            self.text, re.I):
            self.plate_dispense_here = True
        plate = re.search(r"plate|well|shaker|platform|orbital|rotator|rocker|incubator|frame|"
                          r"tapping|\bside\b", low)
        if not plate and not self.plate_dispense_here:
            self._manual_clause(verb, obj, clause)
            return False
        return self._do_shake(verb, clause, obj, reagent_text, section)

    def _do_shake(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if re.search(r"to\s+remove|shake\s+out|\bout\b", low):
            return self._do_remove("remove", clause, obj, reagent_text, section)
        if re.search(r"well\s+before\s+use|bottles?|tubes?|vials?|before\s+(?:use|opening)", low):
            self._manual_clause(verb, obj, clause)
            return False
        if not self._on_plate(clause):
            self._manual_clause(verb, obj, clause)
            return False
        then = _THEN_WAIT.search(clause)
        if then and find_durations(clause[:then.start()]):
            # "shake 1 min at 1000 rpm, then 30 min at RT": the shake, then a wait of its own
            self._do_shake(verb, clause[:then.start()], obj, reagent_text, section)
            self._emit(build_incubate(clause[then.end():]), clause[then.end():])
            return True
        if re.search(r"incubator|\bincubate", low) or find_temperatures(clause):
            self._emit(build_incubate(clause, shaken=True), clause)
            return True
        # "shake 10 min at 300 rpm to dissolve the formazan": a mix, whatever its length; so
        # is "add 200 µl Tris to solubilize the dye and shake 5 min" (the sentence's purpose)
        step = build_shake(clause, resuspend=bool(_TO_DISSOLVE.search(clause) or (
            (here := self.text.find(clause.strip()[:20])) > 0
            and _TO_DISSOLVE.search(self.text[:here]))))
        self._emit(step, clause)
        return True

    # --- read, lid ---------------------------------------------------------------------------

    def _do_read(self, verb, clause, obj, reagent_text, section) -> bool:
        if verb != "read" and _WITH_VOLUME.match(obj) and find_volumes(obj):  # "detected with
            return self._do_develop(verb, clause, obj, reagent_text, section)  # 20 µL X, 20 min"
        low = clause.lower()
        if re.search(r"\b(?:instructions?|manual|certificate|protocol|datasheet|insert|label|"
                     r"section|sds|msds)\b", low) and not find_wavelengths(clause):
            # "Read the kit insert before starting" reads a document: the person's step, listed
            # (never dropped); a wavelength makes it the plate's ("Measure at 562 nm (protocol
            # BCA562)": the reader's program)
            self._manual_clause(verb, obj, clause)
            return False
        if reads_by_eye(clause):  # "read by tilting the plate": the person looks, no reader
            self._manual_clause(verb, obj, clause)
            return False
        if verb != "read" and not _READ_CUES.search(clause) and not any(
                w.role in {"excitation", "emission"} for w in find_wavelengths(clause)):
            self._manual_clause(verb, obj, clause)
            return False
        if verb in {"record", "quantify", "monitor"} and not re.search(
                r"absorb|\bOD\b|optical\s+density|fluoresc|lumines|signal|\bnm\b|reading", clause,
                re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if not self.ctx.plate_phase:
            self._manual_clause(verb, obj, clause)
            return False
        extra = [c for c in getattr(self, "clauses", []) if c != clause and re.search(
            r"\b(?:subtract|correct|reference|correction)\w*\b", c, re.I) and find_wavelengths(c)]
        text = clause + "".join(f"; reference {w.text} nm" for c in extra
                                for w in find_wavelengths(c))
        # "read the plate, excitation 544, emission 590": the roles stated in other clauses
        text += "".join(f"; {w.role} {w.text} nm" for c in getattr(self, "clauses", [])
                        if c != clause and c not in extra for w in find_wavelengths(c)
                        if w.role in {"excitation", "emission"})
        cycle = read_cycle(clause, cycle_context(clause, getattr(self, "clauses", [])))
        if cycle is not None:
            # "read at 15, 30 and 45 min": waits and reads, at the step's (or item's)
            # temperature; "every 30 s for 10 min": one kinetic read
            temps = find_temperatures(clause)
            held = getattr(self, "block_temperature", None)
            temp = temps[0].value if temps else held[1] if held and held[0] == \
                self.sentence.block else None
            if cycle.interval_s is not None and reader_temperature(clause) is not None:
                # "read every 1 min for 20 min at 30 °C": the reader holds the temperature,
                # so the plate stays in it (one program), and no wait of the cycle heats
                cycle, temp = ReadCycle(cycle.waits, program=True, every=cycle.every), None
            for step, named in cycle_steps(text, cycle, temp):
                self._emit(step, clause, mode_named=named)
            return True
        program = _READER_PROGRAM.search(clause)
        if program and find_temperatures(program.group(0)):
            # "read in a reader with a program that incubates with shaking at 28C and measures
            # A600 every 30 min": the plate waits in the reader, then is read
            self._emit(build_incubate(program.group(0), shaken=bool(SHAKING.search(
                program.group(0)))), clause)
        wait = wait_before(self.text)
        if wait and not any(isinstance(d.step, IncubateStep)
                            for d in self.ctx.drafts_at(self.sentence.start)):
            incubation = build_incubate(wait)
            last = self.ctx.drafts[-1].step if self.ctx.drafts else None
            if not (isinstance(last, IncubateStep) and last.duration_s == incubation.duration_s):
                self._emit(incubation, clause)  # "read after 5 min": wait, then read
        step, named = build_read(text)
        settings = apply_settings(step, getattr(self, "text", clause))
        if settings:  # "focal height 7 mm": no field holds it; the person sets it
            step.warnings.append(settings)
        self._emit(step, clause, mode_named=named)
        return True

    def _do_record(self, verb, clause, obj, reagent_text, section) -> bool:
        return self._do_read(verb, clause, obj, reagent_text, section)

    def _do_take(self, verb, clause, obj, reagent_text, section) -> bool:
        """"Take the lid off" (lid), "it takes 15 to 45 minutes" (a wait), else manual."""
        if _LID_WORDS.search(obj):
            return self._do_uncover(verb, clause, obj, reagent_text, section)
        if find_durations(clause) and not find_volumes(clause) and self.ctx.plate_phase \
                and not _TIME_OF_A_TASK.search(clause) and not _INSTRUMENT_TIME.search(clause):
            self._emit(build_incubate(clause), clause)
            return True
        self._manual_clause(verb, obj, clause)
        return False

    def _do_cover(self, verb, clause, obj, reagent_text, section) -> bool:
        # "return unused strips to the pouch" is no lid; "an adhesive strip" is one
        obj = _SEALING_STRIP.sub("sealer", obj)
        if not self.ctx.plate_phase or _TUBE_RE.search(_mask_parens(obj)) or re.search(
                r"\bunused\b|\bstrips?\b|\bpouch\b|^\s*(?:the\s+)?(?:robot(?:'s)?\s+|deck\s+)?"
                r"(?:deck|window|door|enclosure|hood|robot)\b", obj, re.I):
            # ("cover the deck window against light": the robot's housing, no lid on the plate)
            self._manual_clause(verb, obj, clause)
            return False
        if find_durations(clause) or find_temperatures(clause):
            step = build_incubate(clause)
            step.covered = True
            self._emit(step, clause)
            return True
        self._emit(LidStep(action="on"), clause)
        return True

    def _do_uncover(self, verb, clause, obj, reagent_text, section) -> bool:
        if not self.ctx.plate_phase:
            return False
        self._emit(LidStep(action="off"), clause)
        return True
