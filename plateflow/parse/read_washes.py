"""Wash and repeat clauses into steps: one part of the sentence reader
(:class:`~plateflow.parse.sentence_reader.SentenceReader`).

A wash is plate work unless what it washes is off the plate (a pellet, beads, cells in a
tube); "repeat ..." repeats the steps it names, continues a serial dilution, counts more
washes or repeats the last dispense for another liquid.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import DispenseStep, LidStep, RemoveStep, TransferStep, WashStep
from plateflow.model.quantities import resolve
from plateflow.parse.clauses import _mask_parens
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_repeats, find_volumes
from plateflow.parse.read_patterns import _REPEAT_FOR, _TUBE_RE, PLATE_RE, _short
from plateflow.parse.reagents import clean_phrase, is_reagent_phrase
from plateflow.parse.references import repeated_drafts, replaced_index
from plateflow.parse.repeat_steps import repeat_in_place
from plateflow.parse.steps import build_wash
from plateflow.parse.verbs import is_verb_start
from plateflow.parse.wash_rounds import repeat_cycle
from plateflow.parse.washer_programs import program_name, wash_text

_CELL_HANDLING = gated(r"\b(?:trypsini[sz]\w*|trypsin\b|harvest\w*|centrifug\w*|pellet\w*|"
                       r"spin\s+(?:them\s+|the\s+cells\s+)?down)",
                       ("trypsin", "harvest", "centrifug", "pellet", "spin"), re.I)
"""A sentence that harvests or spins cells: its wash ("harvest by trypsinisation, wash once
and resuspend") is of the cells in a tube, not of the plate."""
# (the tests of every wash clause below, compiled once with their first characters)
_OFF_PLATE_OBJECT = lazy_re(r"\b(?:pellets?|beads|tubes?|columns?|resin|blot|gel|tissue|"
                            r"embryos?|filters?|slides?|coverslips?)\b", re.I)
_CELLS = lazy_re(r"\bcells\b", re.I)
_WASH_BY_FILLING = lazy_re(r"^\s*wash\w*\s+(?:\w+\s+)?by\s+(?:filling|adding|dispensing)", re.I)


class WashSteps:
    """Wash and repeat clauses: a mixin of the sentence reader; it uses the reader's ``ctx``,
    ``sentence``, its clause helpers and ``_continue_serial``."""

    def _do_wash(self, verb, clause, obj, reagent_text, section) -> bool:
        masked = _mask_parens(obj)
        off_plate = _OFF_PLATE_OBJECT.search(masked)
        cells_off_plate = _CELLS.search(masked) and (
            self.ctx.tube_context or _TUBE_RE.search(masked) or not (
                self.ctx.plate_phase or self.ctx.plate_mentioned))
        sentence = getattr(self, "text", "") or clause
        cell_work = _CELL_HANDLING.search(sentence) and not PLATE_RE.search(_mask_parens(sentence))
        if (off_plate or cells_off_plate or cell_work) and not PLATE_RE.search(obj):
            # "wash the pellet", "wash cells in the tube"; cells already in the wells are washed
            # on the plate ("Wash the cells 3x with 200 ul PBS" in a plate protocol)
            self._manual_clause(verb, obj, clause)
            return False
        step, info = build_wash(clause)
        detail = bool(_WASH_BY_FILLING.match(clause)) and not find_repeats(clause)
        self._emit(step, clause, inherit=info.get("inherit", False), more=info.get("more", 0),
                   unrolled=info.get("unrolled"), named=info.get("named", True), detail=detail)
        self.ctx.plate_phase = True
        return True

    def _washer_run(self, text: str, section: str) -> bool:
        """A washer's program run (parse.washer_programs): a wash with the program's cycles
        and volume; the same program named again without them runs that wash again."""
        name = (program_name(text) or "").lower()
        clause = wash_text(text)
        if name in self.ctx.wash_programs and not find_repeats(clause) and \
                not find_volumes(clause):
            clause = self.ctx.wash_programs[name]
        if name:
            self.ctx.wash_programs[name] = clause
        return self._do_wash("wash", clause, clause, clause, section)

    def _do_repeat(self, verb, clause, obj, reagent_text, section) -> bool:
        ctx = self.ctx
        if repeat_in_place(ctx, clause, self.sentence.block):
            return True  # "repeat step 29 for all columns": the same step over more wells
        if repeat_cycle(ctx, clause, self.sentence.block, total_only=verb != "repeat"):
            return True  # "flick out / add 250 µL PBS-T / soak 1 min; repeat twice": one wash
        again = repeated_drafts(ctx, clause, self.sentence.block)
        if again:
            swap = getattr(self, "substitution", None)
            swapped = replaced_index(again, swap[1]) if swap else None
            for index, draft in enumerate(again):  # "Repeat steps 4-6": once more, in order
                if index == swapped:
                    # "..., but add 100 µL of conjugate in place of the sera": that addition
                    new = swap[0] if is_verb_start(swap[0].lower()) else f"Add {swap[0]}"
                    self._clause(new, section)
                    continue
                step = draft.step.model_copy(deep=True)
                step.warnings = [*step.warnings, f"repeats line {draft.span.line}"]
                before = len(ctx.drafts)
                self._emit(step, clause, more=draft.more, unrolled=draft.unrolled,
                           named=draft.named)
                for copy in ctx.drafts[before:]:
                    # the count the text gave that step ("three more times for a total of
                    # four washes") is resolved later, from these: the copy keeps them
                    copy.total, copy.extra_repeats = draft.total, draft.extra_repeats
                    copy.cycle_rounds = draft.cycle_rounds
                    # "Wash by filling each well with 400 µL" says how that step's wash is
                    # done: its copy is no extra wash cycle either (4 washes became 5)
                    copy.detail = draft.detail
            return True
        last = next((d for d in reversed(ctx.drafts)
                     if not isinstance(d.step, RemoveStep | LidStep)), None)
        if last is not None and isinstance(last.step, TransferStep):
            return self._continue_serial(last, clause)
        washish = last is not None and (isinstance(last.step, WashStep) or (
            isinstance(last.step, DispenseStep) and "wash" in last.step.reagent.lower()))
        if not washish and re.search(r"\b(?:wash\w*|rins\w*|aspiration)\b", clause, re.I):
            step, info = build_wash(clause)
            self._emit(step, clause, inherit=True, named=info["named"])
            ctx.plate_phase = True
            return True
        other = _REPEAT_FOR.search(obj)
        if not washish and last is not None and isinstance(last.step, DispenseStep) and other \
                and not last.step.from_layout:
            # "Repeat steps 7 and 8 for dilution tube #8-#1": the same dispense, another liquid
            liquid = clean_phrase(other.group("what"))
            if _TUBE_RE.search(liquid) and not PLATE_RE.search(liquid):
                self._add_manual(clause)  # "Repeat this process for tubes 3 through 6"
                return True
            if liquid and is_reagent_phrase(liquid):
                step = last.step.model_copy(deep=True)
                step.reagent, step.target, step.warnings = liquid, "all", [
                    f"repeats the dispense of line {last.span.line} for {liquid}; give its "
                    "target wells"]
                self._emit(step, clause)
                ctx.subject = liquid
                return True
        if not washish:
            if ctx.drafts:
                ctx.warn(f"line {self.sentence.line}: repeat instruction not applied "
                         f"(it follows no wash): '{_short(clause)}'")
            return False
        hits = find_repeats(clause)
        by_role = {h.role: int(resolve(h.value) or 1) for h in hits}
        if verb != "repeat" and "plain" in by_role and "more" not in by_role:
            by_role["total"] = by_role.pop("plain")  # "do this 3 times": 3 in all
        if "total" in by_role:
            last.more = 0
            last.unrolled = None
            last.total = by_role["total"]
        else:
            extra = by_role.get("more") or by_role.get("plain") or 1
            if "more" not in by_role and "plain" in by_role:
                last.step.warnings.append(
                    f"'repeat {extra} times' read as {extra} more washes")
            last.extra_repeats += extra
        return False
