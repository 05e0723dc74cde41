"""Sentences that are not plate work: one part of the sentence reader
(:class:`~plateflow.parse.sentence_reader.SentenceReader`).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import (
    ManualStep,
)
from plateflow.model.quantities import resolve
from plateflow.parse.clauses import (
    _mask_parens,
    is_base_verb_start,
)
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.manual_sections import _manual_section, _quantities
from plateflow.parse.quantities import (
    find_durations,
    find_repeats,
    find_temperatures,
    find_volumes,
    find_wavelengths,
)
from plateflow.parse.questions import question_topic
from plateflow.parse.read_patterns import (
    _ORDER_NOTE,
    _OVERVIEW_INTRO,
    _TUBE_CUES,
    _TUBE_RE,
    PLATE_RE,
)
from plateflow.parse.reagents import (
    clean_phrase,
    is_generic,
    is_reagent_phrase,
)
from plateflow.parse.sections import _SECTION_MATERIALS
from plateflow.parse.segment import Sentence
from plateflow.parse.steps import (
    build_incubate,
)
from plateflow.parse.tables import _column_roles

_BARE_SPIN = lazy_re(r"^\W*(?:centrifuge|spin)(?:\s+(?:down|briefly|it))?\s*(?:at\s+|for\s+)?\d",
                     re.I)
""" "Centrifuge 1 min, 1000 x g", "spin at 200 x g": a spin that names no vessel."""
_SPIN = lazy_re(r"^\W*(?:centrifuge|spin)\b", re.I)
_STRENGTH_LEAD = lazy_re(r"^\s*(?:up\s+)?(?:/\s*[a-z]+\s+)?(?:\d+(?:\.\d+)?\s*%\s*)?")
_EACH = lazy_re(r"^\s*(?:each|every|individual)\b", re.I)
_MANNER_WORDS = lazy_re(r"\b(?:well|thoroughly|gently|it|them|for\s+use)\b", re.I)
_NOT_A_LIQUID = lazy_re(
    r"^(?:\d|the\s+plate|plates?$|wells?$|all\b|reagents?$|kit\b|plus\b|and\b|or\b|"
    r"with\b|of\b|for\b|to\b|per\b|extra\b)", re.I)


_REFERENCE_WORDS = gated(r"\b(?:reference|correction|corrected|background)\b",
                         ("reference", "correct", "background"), re.I)
_READ_WORDS = lazy_re(r"\b(?:read(?!ings?\b)|measur(?!ements?\b)|record|determin|scan|detect|"
                     r"quantif)\w*", re.I)
"""A sentence that says a read (not the noun: "a reference reading at 630 nm")."""


def _is_plate_step_header(cells: list[str]) -> bool:
    """A step table's header that names an action, its volume and its time: the plate run
    written as a table, which ends a materials or preparation list above it."""
    roles = _column_roles(cells)
    return roles is not None and {"action", "volume", "time"} <= set(roles.values())


class NoteSteps:
    """Sentences that are not plate work: overviews, released headings, order notes, conditional
    references and manual clauses. A mixin of the sentence reader; it uses the reader's
    ``ctx``, ``span``, ``sentence`` and its clause helpers.
    """

    def _overview(self, sentence: Sentence) -> bool:
        """Bullets after "The assay involves the following steps:" that only name the steps.

        Such an overview ("Coating of antigen ...", "Washing off unbound antibodies")
        precedes the real procedure; its items carry no quantities.
        """
        text = self.clean(sentence.raw)
        if sentence.kind == "para" and _OVERVIEW_INTRO.search(text):
            self.overview_after = sentence.block
            return False
        after = getattr(self, "overview_after", None)
        if after is None and sentence.kind == "list" and _OVERVIEW_INTRO.search(
                sentence.heading or ""):
            after = self.overview_after = sentence.block  # the intro is the list's heading
        if after is None:
            return False
        if sentence.kind != "list" or re.fullmatch(r"\d.*", sentence.mark or "") or (
                find_volumes(text) or find_durations(text) or find_temperatures(text)
                or find_repeats(text)):
            self.overview_after = None
            return False
        return True

    def _released(self, sentence: Sentence, section: str) -> str:
        """A materials list ends where a numbered procedure starts without its own heading.

        "Solutions needed" followed (after a blank line) by "1. Dilute ... 2. Add 100 µL
        ..." is a procedure: from the item numbered 1 whose text is an instruction, the
        sentences under that heading are read as steps again.  A step table's header (an
        action, a volume and a time column) ends a materials or a preparation list the same way.
        """
        if section not in ("none", "manual"):
            return section
        if self.released_heading is not None and sentence.heading == self.released_heading:
            return "normal"
        if sentence.kind == "table" and _is_plate_step_header(sentence.cells) and (
                section == "manual" or _SECTION_MATERIALS.search(sentence.heading or "")):
            # "PREP ..." then "STEP | ACTION | VOL | TIME | TEMP": the run's own step table
            self.released_heading = sentence.heading
            return "normal"
        if section != "none":
            return section
        if (sentence.kind == "list" and re.fullmatch(r"(?:step\s*)?1[.):|]?", sentence.mark, re.I)
                and _SECTION_MATERIALS.search(sentence.heading or "")
                and is_base_verb_start(self.clean(sentence.raw))):
            self.released_heading = sentence.heading
            return "normal"
        return section

    def _order_note(self, text: str, sentence: Sentence) -> None:
        """A note that orders a wait before an addition ("incubate 15 min before adding stop");
        a labelled question's topic ("Q: Then the standards?"), the liquid its answer adds."""
        self.ctx.subject = question_topic(sentence.raw) or self.ctx.subject
        match = _ORDER_NOTE.search(text)
        if match and find_durations(match.group("wait")):
            self.ctx.order_notes.append((build_incubate(match.group("wait")),
                                         clean_phrase(match.group("what")), self.span))

    def _conditional_reference(self, text: str, sentence: Sentence,
                               conditional: bool = True) -> bool:
        """ "If your reader allows it, use 570 nm as reference": keep the reference wavelength.

        The main line of the protocol stays as written; the optional correction is
        added to the read with a warning, so a reader without a second filter can drop it.
        """
        waves = find_wavelengths(text)
        references = [float(resolve(w.value) or 0) for w in waves if w.role == "reference"]
        if not references and waves and re.search(r"\b(?:reference|correction|dual|"
                                                  r"background|subtract)", text, re.I):
            references = [float(resolve(w.value) or 0) for w in waves]
        if not references:
            return False
        self.ctx.pending_references.append((references, sentence.line, conditional))
        return True

    def _reference_remark(self, text: str, sentence: Sentence) -> bool:
        """ "Set the wavelength correction to 540 nm", "Use 570 nm as the reference
        wavelength", "Wavelength correction: 620 nm": a sentence that gives only a reference
        wavelength (no volume, no wavelength to read at) is the reference of the read nearest
        to it, not a read of its own at that wavelength."""
        if not _REFERENCE_WORDS.search(text) or find_volumes(text):
            return False
        waves = find_wavelengths(text)
        if not waves or any(w.role not in {"reference", ""} for w in waves):
            return False
        if any(w.role == "" for w in waves) and any(w.role == "reference" for w in waves):
            return False  # "absorbance 450 nm, reference 570 nm": the read and its reference
        if _READ_WORDS.search(text):
            return False  # "Read background absorbance at 540 nm" is a read of its own
        return self._conditional_reference(text, sentence, conditional=False)

    def _manual_clause(self, verb: str, obj: str, clause: str) -> None:
        ctx = self.ctx
        if not self.manual_here:
            self.manual_verb = verb
        self.manual_here = True
        if clause not in self.manual_parts:
            self.manual_parts.append(clause)
        if _TUBE_RE.search(_mask_parens(clause)) or (_TUBE_CUES.search(clause) and not (
                ctx.plate_phase and (_BARE_SPIN.match(clause) or (
                    _SPIN.match(clause) and PLATE_RE.search(_mask_parens(clause)))))):
            # (a bare "Centrifuge 1 min, 1000 x g" spins the plate, and so does "Spin the plate
            # briefly": the incubation after it is still the plate's)
            ctx.tube_context = True
        if verb in {"dilute", "prepare", "reconstitute", "make", "thaw", "mix", "dissolve",
                    "combine", "warm", "equilibrate", "bring"}:
            # "Dissolve/dilute X", "Dilute 7.5% BSA to 1%": the liquid without verb or strength
            phrase = clean_phrase(_STRENGTH_LEAD.sub("", obj))
            phrase = _MANNER_WORDS.sub("", phrase).strip(" ,")
            if phrase and is_reagent_phrase(phrase) and not is_generic(phrase) and \
                    not _NOT_A_LIQUID.match(phrase) and "%" not in phrase[:3]:
                each = _EACH.match(obj)
                # "Dilute each lysate 1:50 ..., then put 100 µL per well": one liquid per
                # layout sample, so the next addition keeps the "each" that says so
                ctx.subject = f"{each.group(0).strip()} {phrase}" if each and not \
                    _EACH.match(phrase) else phrase

    def _add_manual(self, text: str) -> None:
        key = f"{self.sentence.start}"
        if key in self.ctx.manual_keys:
            return
        self.ctx.manual_keys.add(key)
        self.ctx.manual.append(ManualStep(
            text=text, section=_manual_section(text, getattr(self, "manual_verb", "")),
            quantities=_quantities(text), span=self.span))
