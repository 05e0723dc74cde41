"""Clauses that take liquid out of the wells into steps: remove, aspirate, discard, pour, tap.
One part of the sentence reader (:class:`~plateflow.parse.sentence_reader.SentenceReader`).

An aspiration that picks up liquid for the next dispense is no emptying; taking off a lid,
discarding tips or tubes, and emptying tubes are no plate steps.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import RemoveStep, TransferStep
from plateflow.parse.clauses import _mask_parens
from plateflow.parse.lazy import lazy_re
from plateflow.parse.pickups import is_pickup_before_dispense
from plateflow.parse.quantities import find_volumes
from plateflow.parse.read_patterns import (
    _INTO_RESERVOIR,
    _LID_WORDS,
    _MEDIUM_FROM_CELLS,
    _NOT_LIQUID,
    _PICKUP,
    _TUBE_RE,
)
from plateflow.parse.reagents import clean_phrase, is_generic, is_reagent_phrase
from plateflow.parse.steps import build_remove

_WASTE_PLACE = lazy_re(
    r"\b(?:in)?to\s+(?:the\s+)?(?:liquid\s+)?(?:waste|trash)(?:\s+(?:reservoir|trough|container|"
    r"bottle|tray|bin|tube))?", re.I)
"""Where an emptying goes: "to the waste reservoir", "into the trash trough"."""


_WHOLE_PLATE = lazy_re(r"^\s*(?:the\s+|your\s+|this\s+)?(?:(?!(?:of|from|in|on|off|out|and|or)\b)"
                      r"[A-Za-z0-9-]+\s+){0,2}?(?:micro)?plates?\b(?!\s+contents)(?!['’]s)", re.I)
""""Discard the plate (into bleach)", "discard the source plate": the object is the plate
itself (whatever its name), not what it holds."""
_INTO_WASTE = lazy_re(r"^\s*(?:(?:in|into|to)\s+(?:the\s+)?(?:trash|waste|bin)\b)", re.I)
"""Where a liquid just drawn goes: "(discarded) into the trash", "to waste"."""
_THEN_TO_WASTE = lazy_re(
    r"\band\s+(?:then\s+)?(?:drops?|throws?|dumps?|puts?|discards?|empt(?:y|ies))\s+(?:it|them)\s+"
    r"(?:in|into|to)\s+(?:the\s+)?(?:trash|waste|bin)\b", re.I)
"""The liquid just drawn sent to waste in the next clause: "aspirate 5 µL ... and drop it in
the trash" (a verb the reader has no action for: the draw itself is the emptying)."""
_BY_WASHING = lazy_re(r"\bby\s+(?:washing|rinsing)\b", re.I)
"""An emptying done by washing ("remove the unbound dye by rinsing ... with"): a wash."""


_LEFT_IN_TIPS = lazy_re(r"\b(?:left|remaining|that\s+is\s+left)\s+in\s+the\s+tips?\b", re.I)
"""The liquid a dilution series took up last: "throw away the 100 µL left in the tips"."""


_TAP_TO_MIX = lazy_re(
    r"\bto\s+mix\b|\bfor\s+mixing\b|\bso\s+(?:that\s+)?(?:it|they|the\s+\w+)\s+mix(?:es)?\b|"
    r"\b(?:on|against)\s+(?:the|its|both)\s+sides?\b", re.I)
"""A tap that mixes: its purpose, or the plate's sides as where it is tapped."""

class LiquidOutSteps:
    """Clauses that empty the wells: a mixin of the sentence reader; it uses the reader's
    ``ctx``, ``sentence``, ``pickup``, its clause helpers and ``_do_uncover``/``_do_shake``."""

    def _do_remove(self, verb, clause, obj, reagent_text, section) -> bool:
        masked = _mask_parens(obj)
        if _LEFT_IN_TIPS.search(masked) and self._discard_chain_end(clause, masked):
            return True
        means = _BY_WASHING.search(masked)
        if means and verb in {"remove", "take"}:
            # "Remove unbound dye by rinsing 4 times with 200 µl X": the wash is the step
            rest = obj[means.end():].strip()
            return self._do_wash("wash", f"Wash {rest}", rest, rest, section)
        drawn = self.pickup
        if verb in {"discard", "dispose", "waste"} and drawn and drawn in self.text and \
                find_volumes(drawn) and self.ctx.plate_phase:
            # "Aspirate 100 µL from row F and discard it": what was drawn goes to waste
            self.pickup = None
            self._emit(build_remove(drawn), drawn)
            return True
        to_waste = re.search(r"\b(?:waste|trash)\b", masked, re.I) or (
            "and " in self.text and _THEN_TO_WASTE.search(self.text))
        if verb in {"aspirate", "remove", "withdraw", "asp", "take", "draw"} and not to_waste \
                and (_PICKUP.search(masked) and verb not in {"take", "draw"}
                     or is_pickup_before_dispense(clause, getattr(self, "clauses", []))):
            self.pickup = clause  # a pick-up for the dispense that follows, not an emptying
            self.block_pickup = (self.sentence.block, clause)
            return False
        whole = _WHOLE_PLATE.match(masked) if verb in {"remove", "take"} else None
        if whole and not masked[whole.end():].strip(" .,;!"):
            # "Remove the plate and read it", "End of run. Remove the plate.": the plate itself
            # leaves the deck (as "remove the plate from the deck" does), no liquid leaves it
            self._manual_clause(verb, obj, clause)
            return False
        if verb in {"remove", "take"} and _LID_WORDS.search(masked) and not re.search(
                r"residual|liquid|solution|contents|fluid|supernatant", masked, re.I):
            return self._do_uncover(verb, clause, obj, reagent_text, section)
        # the object before a remark ("remove medium with a multichannel, tips at the edge"):
        # the tips of a manner note are not what is removed ("remove the tips, ..." is)
        sent = _THEN_TO_WASTE.search(masked)  # ("... and drop it in the trash with the tips")
        head = masked[:sent.start()] if sent else masked
        if _NOT_LIQUID.search(re.split(r"[,;]", head, maxsplit=1)[0]) and not re.search(
                r"residual|liquid|solution|buffer|contents|fluid|supernatant|antibod|antigen",
                masked, re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if verb == "invert" and not re.search(r"to\s+(?:remove|discard|empty|drain)|onto|"
                                              r"\bon\s+(?:\w+\s+)?(?:paper|towels?|tissue)|"
                                              r"over|sink|waste|\band\s+tap", clause, re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if verb in {"discard", "remove", "throw"} and re.match(
                r"^\s*(?:(?:it|them)\b|[.;,!]?\s*$)", obj, re.I) and not _PASSIVE_SUBJECT(
                    reagent_text, obj):
            return False  # "... and discard (it)": the liquid just drawn, not the wells
            # ("The medium was removed." names what leaves in its subject: it is a step)
        last = self.ctx.drafts[-1] if self.ctx.drafts else None
        if verb in {"discard", "drop", "throw"} and _INTO_WASTE.match(obj) and \
                last is not None and isinstance(last.step, RemoveStep) and last.span is self.span:
            return True  # "50 µL is aspirated from G1 and discarded into the trash": that one
        if verb == "discard" and (re.search(r"\btips?\b|\btubes?\b|\bunused\b|\bremaining\s+"
                                            r"(?:reagent|solution)", masked, re.I)
                                  or _WHOLE_PLATE.match(masked)):
            # "discard the plate (bleach)": the plate goes to waste after the run, bench work
            self._manual_clause(verb, obj, clause)
            return False
        early = verb in {"flick", "decant", "dump"} and not _TUBE_RE.search(masked) and \
            not self.ctx.tube_context
        # "Remove media from the plated cells" with a plate named: the cells grow in the wells
        # (a passive's liquid is its subject: "the medium was removed from all wells")
        told = masked if reagent_text == obj else _mask_parens(f"{reagent_text} {obj}")
        cells = bool(_MEDIUM_FROM_CELLS.search(told)) and not _TUBE_RE.search(masked) and (
            bool(re.search(r"\bplated\b|\bwells?\b|\bcolumns?\s+\d|\brows?\s+[A-P]\b", masked,
                           re.I)) or self.ctx.plate_mentioned)
        if not self._on_plate(_WASTE_PLACE.sub(" ", clause)) and not early and not cells:
            # ("aspirate to the waste reservoir": the waste's vessel is no tube work)
            self._manual_clause(verb, obj, clause)
            return False
        if cells:
            self.ctx.plate_phase = True
        if verb in {"remove", "withdraw"} and _TUBE_RE.search(masked):
            self._manual_clause(verb, obj, clause)
            return False
        self._emit(build_remove(clause), clause)
        return True

    def _do_pour(self, verb, clause, obj, reagent_text, section) -> bool:
        into_reservoir = _INTO_RESERVOIR.search(obj)
        if re.search(r"\b(?:off|out)\b|contents|liquid|solution", obj, re.I) and not \
                into_reservoir:
            return self._do_remove(verb, clause, obj, reagent_text, section)
        self._manual_clause(verb, obj, clause)
        if into_reservoir:
            # "Pour the working solution into a reservoir": the liquid the next step draws
            phrase = clean_phrase(obj[:into_reservoir.start()])
            if phrase and is_reagent_phrase(phrase) and not is_generic(phrase):
                self.ctx.subject = phrase
        return False

    def _do_tap(self, verb, clause, obj, reagent_text, section) -> bool:
        if _TAP_TO_MIX.search(obj) and not re.search(
                r"\bout\b|\bdry\b|towel|paper|tissue|blot|upside|invert", obj, re.I):
            # "Tap the plate on the sides a few times to mix", "tap the frame so it mixes":
            # the purpose (or the plate's sides) says it is a mix
            return self._do_shake("tap", clause, obj, reagent_text, section)
        if re.search(r"\bout\b|\bdry\b|\bon(?:to)?\b|against|upside|invert|towel|paper|tissue|"
                     r"blot|remove|residual", obj, re.I):
            return self._do_remove(verb, clause, obj, reagent_text, section)
        return self._do_shake("tap", clause, obj, reagent_text, section)

    def _discard_chain_end(self, clause: str, masked: str) -> bool:
        """ "After mixing column 10 throw away the 100 µL left in the tips": the series' last
        column gives up that volume to waste, as every earlier column gave it to the next
        (the series' last wells would else hold more than the others)."""
        last = self.ctx.drafts[-1].step if self.ctx.drafts else None
        volumes = find_volumes(masked)
        if not isinstance(last, TransferStep) or not last.targets or not volumes:
            return False
        sources = set(last.sources)
        ends = [well for well in last.targets if well not in sources]
        step = build_remove(clause)
        step.target, step.volume_ul = ends, volumes[0].value
        self._emit(step, clause)
        return True


def _PASSIVE_SUBJECT(reagent_text: str, obj: str) -> bool:  # noqa: N802 - reads as a test
    """A passive clause names what leaves in its subject ("The medium was discarded"),
    where an imperative's empty object is the liquid just drawn ("... and discard")."""
    subject = (reagent_text or "").strip()
    return bool(subject) and subject != obj.strip() and not re.fullmatch(
        r"(?:it|they|them|this|that)", subject, re.I)
