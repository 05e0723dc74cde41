"""Clauses that put something somewhere ("place", "put", "return", "load" ... the plate or a
liquid): a liquid into wells is an addition, the plate into the reader its read, onto a shaker a
shake, into an incubator a wait; a mixin of the sentence reader (out of read_liquids.py)."""

from __future__ import annotations

import re

from plateflow.parse.clauses import _mask_parens
from plateflow.parse.lazy import lazy_re
from plateflow.parse.pronoun_wells import into_named_wells
from plateflow.parse.quantities import (
    find_durations,
    find_temperatures,
    find_volumes,
    find_wavelengths,
)
from plateflow.parse.read_patterns import _LIQUID_INTO_PLATE, _TUBE_RE, PLATE_RE
from plateflow.parse.reagents import clean_phrase, is_reagent_phrase
from plateflow.parse.verbs import ACTIONS, clause_verb

_STARTS_A_READ = lazy_re(r"\bstart\w*\s+(?:the\s+|a\s+)?(?:kinetic\s+)?(?:run|read(?:ing)?|"
                         r"measurements?)\b", re.I)
""" "... and start the kinetic run": the read of a placed plate, said by its start."""
_FROM_WELLS = lazy_re(r"\bfrom\s+(?:the\s+)?(?:wells?\s+|rows?\s+|columns?\s+)?"
                      r"(?:[A-P]\d{1,2}\b|(?<=row\s)[A-P]\b|(?<=rows\s)[A-P]\b|"
                      r"(?<=column\s)\d{1,2}\b|(?<=columns\s)\d{1,2}\b)", re.I)
"""A source that is a well, row or column of the plate ("from row A", "from B3", "column 1")."""


class PlacingSteps:
    """The "place"/"put"/"return" handler of the sentence reader; it uses the reader's
    ``ctx``, ``text``, ``clauses`` and the other handlers."""

    def _do_place(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if _FROM_WELLS.search(clause) and find_volumes(clause):
            # "move 50 µL from row A to row B": liquid goes from wells to wells
            return self._do_transfer("transfer", clause, obj, reagent_text, section)
        if re.search(r"\blid\b|\bseal", low):
            return self._do_cover(verb, clause, obj, reagent_text, section)
        if re.search(r"\b(?:plate\s+)?washer\b|\bwash(?:ing)?\s+station\b", low) and \
                self.ctx.plate_phase:
            return self._do_wash("wash", clause, obj, reagent_text, section)  # automated wash
        if "reader" in low or "spectrophotometer" in low or "luminometer" in low:
            return self._placed_read(clause, obj, reagent_text, section)
        if re.search(r"\bin(?:to)?\s+(?:the\s+)?(?:(?:each\s|all\s)?wells?|[a-p]\d\d?)\b", low) or (
                find_volumes(clause) and PLATE_RE.search(low)) or (
                find_volumes(clause) and self.ctx.plate_phase
                and into_named_wells(self.text, clause)):
            # ("put 100 µL medium in them": the wells the sentence named before)
            if re.search(r"following\s*:?\s*$", low):
                self.ctx.table_dispense = True
                self.ctx.plate_phase = True
                return True
            return self._do_dispense(verb, clause, obj, reagent_text, section)
        if _LIQUID_INTO_PLATE.match(_mask_parens(obj)):
            # "Place the diluted samples in the reaction plate": a liquid goes into the wells
            return self._do_dispense(verb, clause, obj, reagent_text, section)
        put_in = re.match(r"^\s*in\s+(?!\d[\d.,]*\s*(?:°|℃|º|deg))(?P<liquid>[^,;]+?)\s*[.,;]?\s*$",
                          obj, re.I)  # ("put in 25 ℃ ...": a place at a temperature, no liquid)
        if verb == "put" and put_in and self.ctx.plate_phase and is_reagent_phrase(
                clean_phrase(put_in.group("liquid"))):
            # "Put in secondary antibody": the wells are the place already in use
            return self._do_dispense(verb, clause, obj, put_in.group("liquid"), section)
        if re.search(r"following\s*:?\s*$", low) and PLATE_RE.search(low):
            self.ctx.table_dispense = True
            self.ctx.plate_phase = True
            return True
        if "shaker" in low or "rotator" in low or "rocker" in low:
            if any(not c.endswith(clause) and (hit := clause_verb(c)) is not None
                   and ACTIONS.get(hit.lemma) in {"shake", "mix", "agitate", "incubate"}
                   for c in getattr(self, "clauses", [])):
                return False  # "Place ... on a shaker and shake for 1 hr": one step (not this
                # clause itself after its label, "Mix: put the plate on a shaker for 2 min")
            return self._do_shake("shake", clause, obj, reagent_text, section)
        if _STARTS_A_READ.search(clause) and find_wavelengths(clause):
            # "Return the plate and start the kinetic run at once: absorbance 405 nm, ...":
            # the plate goes back for its read, whatever settings follow
            return self._placed_read(clause, obj, reagent_text, section)
        if re.search(r"incubator|oven|water\s*bath", low) or (
                find_durations(clause) and find_temperatures(clause) and (
                    PLATE_RE.search(low) or (self.ctx.plate_phase and not _TUBE_RE.search(low)
                                             and not self.ctx.tube_context))):
            # "cover, and place at 4 °C overnight" after a plate step: the plate waits there
            return self._do_incubate("incubate", clause, obj, reagent_text, section)
        self._manual_clause(verb, obj, clause)
        return False
