"""Passes over the draft steps that settle the reads: restated reads merge, a read written
before its incubation moves after it, a read with no mode takes the mode the text around
it names, and reference wavelengths from conditional sentences join the nearest read.
The passes run from :func:`plateflow.parse.reorder.finalize`.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import IncubateStep, LidStep, ReadStep, ShakeStep
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.read_settings import merge_settings
from plateflow.parse.steps import read_mode
from plateflow.parse.wavelengths import find_wavelengths
from plateflow.parse.word_order import reader_placement


def _empty_placement(draft: Draft) -> bool:
    step = draft.step
    return isinstance(step, ReadStep) and step.wavelength_nm is None and not step.excitation_nm \
        and not step.emission_nm and not draft.mode_named \
        and (draft.placement or reader_placement(draft.span.text)) \
        and not _SAYS_A_READ.search(draft.span.text)


_SAYS_A_READ = lazy_re(r"\b(?:read(?!er|ing\s+position)|measur|record|scan|baseline|detect)\w*",
                       re.I)
"""A placement sentence that says a measurement too ("... and read the baseline")."""


def drop_placements(drafts: list[Draft]) -> list[Draft]:
    """ "Put the plate into the reader and pre-warm it 5 min at 37 °C. Add the substrate ...
    Read fluorescence": putting the plate in the reader says nothing of a measurement; when
    the text reads the plate later, that read is the one."""
    keep = []
    for index, draft in enumerate(drafts):
        if _empty_placement(draft) and any(isinstance(d.step, ReadStep)
                                           for d in drafts[index + 1:]):
            continue
        if draft.placement and isinstance(draft.step, ReadStep) and any(
                isinstance(d.step, ReadStep) and d.span.start == draft.span.start
                for d in drafts[index + 1:]):
            continue  # "Load the plate into the GloMax ...: injector adds X, integration 10 s"
        keep.append(draft)
    return keep


def _reference_only(draft: Draft) -> bool:
    """The read's sentence names wavelengths, every one of them a reference ("We also read
    680 nm as a reference and subtract it"): a second filter of the read before it."""
    step = draft.step
    if not isinstance(step, ReadStep) or step.excitation_nm or step.emission_nm:
        return False
    hits = find_wavelengths(draft.span.text)
    return bool(hits) and all(hit.role == "reference" for hit in hits)


def merge_reads(drafts: list[Draft]) -> list[Draft]:
    """Consecutive reads where one adds nothing new ("Read plate. TMB dual read 450/650")."""
    out: list[Draft] = []
    for draft in drafts:
        step = draft.step
        if isinstance(step, ReadStep) and out and isinstance(out[-1].step, ReadStep):
            last = out[-1].step
            # the same read in two steps of the text is two reads: only a read that adds
            # nothing, or one restated in the same step, merges (issue 15: nothing merged)
            waves = (last.wavelength_nm, last.excitation_nm, last.emission_nm)
            if last.wavelength_nm is not None and not last.excitation_nm and \
                    _reference_only(draft):
                for ref in [step.wavelength_nm, *step.reference_nm]:
                    if ref is not None and ref != last.wavelength_nm and \
                            ref not in last.reference_nm:
                        last.reference_nm.append(ref)
                continue
            if out[-1].block == draft.block and step.wavelength_nm is not None and \
                    step.wavelength_nm in last.reference_nm and not step.reference_nm and \
                    step.excitation_nm is None and step.emission_nm is None:
                continue  # "Read at 450 nm; set the wavelength correction to 540 nm": its reference
            if last.emission_nm and step.emission_nm and last.emission_nm != step.emission_nm:
                out.append(draft)  # "read donor at 450 nm" / "read acceptor at 610 nm": two
                continue
            if last.wavelength_nm is None or step.wavelength_nm is None or (
                    last.wavelength_nm == step.wavelength_nm and out[-1].block == draft.block):
                if out[-1].block != draft.block and waves == (
                        step.wavelength_nm, step.excitation_nm, step.emission_nm) and any(waves):
                    out.append(draft)  # the same fluorescence read stated twice
                    continue
                if last.wavelength_nm is None:
                    last.wavelength_nm = step.wavelength_nm
                for ref in step.reference_nm:
                    if ref not in last.reference_nm and ref != last.wavelength_nm:
                        last.reference_nm.append(ref)
                if not out[-1].mode_named and draft.mode_named:
                    last.mode = step.mode
                    out[-1].mode_named = True
                last.excitation_nm = last.excitation_nm or step.excitation_nm
                last.emission_nm = last.emission_nm or step.emission_nm
                if step.count > last.count and last.interval_s is None:
                    # "Start the read at once: A405, read every 30 s for 60 min": the
                    # restatement says how often; a kinetic read keeps its reads
                    last.count, last.interval_s = step.count, step.interval_s
                if last.temperature_c is None:
                    last.temperature_c = step.temperature_c
                merge_settings(last, step)  # "Read plate. Bottom read, gain 80": kept
                last.warnings = [w for w in last.warnings if not (  # (or its fluorescence pair)
                    w.startswith("no read wavelength") and (
                        last.wavelength_nm is not None or last.excitation_nm is not None))]
                continue
        out.append(draft)
    return out


def reorder_reads(drafts: list[Draft], ctx: ParseContext) -> list[Draft]:
    """A final read written before the incubation that follows it moves after it."""
    reads = [i for i, d in enumerate(drafts) if isinstance(d.step, ReadStep)]
    if not reads:
        return drafts
    index = reads[-1]
    after = index + 1
    while after < len(drafts) and isinstance(drafts[after].step, IncubateStep | LidStep):
        after += 1
    waits = [d for d in drafts[index + 1:after] if isinstance(d.step, IncubateStep)]
    if not waits:
        return drafts
    read = drafts[index]
    read.moved = True
    read.step.warnings.append(
        f"moved after the incubation on line {waits[-1].span.line}: the text reads the plate "
        "before the incubation that the readout needs")
    ctx.warn(f"line {read.span.line}: the read was moved after the incubation written after it")
    return drafts[:index] + drafts[index + 1:after] + [read] + drafts[after:]


_BEFORE_READ = lazy_re(r"\b(?:before|prior\s+to)\s+(?:the\s+)?(?:first\s+|initial\s+|each\s+)?"
                      r"(?:read(?:ing|out)?s?|measurements?|detection)\b", re.I)
"""A step that says it comes before the read ("shake 5 s before the first read")."""


def steps_before_read(drafts: list[Draft], ctx: ParseContext) -> list[Draft]:
    """A shake or wait written after a read that says it comes before it ("7. Read every 10
    min for 2 h. 8. Shake 5 s orbital before the first read") moves in front of that read,
    with a warning: the text's words order them, not its lines."""
    out = list(drafts)
    for index in range(1, len(out)):
        draft, before = out[index], out[index - 1]
        if isinstance(draft.step, ShakeStep | IncubateStep) and isinstance(
                before.step, ReadStep) and _BEFORE_READ.search(draft.span.text) and \
                before.span.start != draft.span.start:
            out[index - 1], out[index] = draft, before
            draft.moved = True
            draft.step.warnings.append(f"moved before the read of line {before.span.line}: the "
                                       "text says it comes before the read")
            ctx.warn(f"line {draft.span.line}: the {draft.step.op} was moved before the read "
                     "it says it precedes")
    return out


def _text_mode(text: str) -> str | None:
    """The read mode a whole text is about: the one its words name most often."""
    counts = {mode: len(regex.findall(text)) for mode, regex in _MODE_WORDS}
    best = max(counts, key=counts.__getitem__)
    return best if counts[best] else None


_MODE_WORDS = (
    ("fluorescence", lazy_re(r"fluoresc|excitation|emission|\brfu\b", re.I)),
    ("luminescence", lazy_re(r"lumines|luminometer|\brlu\b|lucifer|glow", re.I)),
    ("absorbance", lazy_re(r"absorb|\bOD\s?\d{3}|optical\s+density|colou?rimetric", re.I)),
)


def infer_read_modes(drafts: list[Draft], text: str) -> None:
    """A read that names no mode takes the mode the text around it names (luminometer ...).

    With no mode word near the read ("Run plate on a plate reader"), the mode the
    whole text is about decides ("a fluorescent nucleic acid stain").
    """
    for draft in drafts:
        if isinstance(draft.step, ReadStep) and not draft.mode_named:
            window = text[max(0, draft.span.start - 300):draft.span.end + 300]
            mode = read_mode(window)
            if mode is None and draft.step.wavelength_nm is None:
                mode = _text_mode(text)
            if mode and mode != draft.step.mode:
                draft.step.mode = mode
                if mode != "absorbance":
                    draft.step.warnings = [w for w in draft.step.warnings
                                           if not w.startswith("no read wavelength")]
                    draft.step.wavelength_nm = None if mode == "fluorescence" else \
                        draft.step.wavelength_nm


def apply_pending_references(drafts: list[Draft], ctx: ParseContext) -> None:
    """Reference wavelengths said in a sentence of their own (a conditional one, or "Set the
    wavelength correction to 540 nm") join the read nearest to it."""
    reads = [d for d in drafts if isinstance(d.step, ReadStep) and d.step.mode == "absorbance"]
    for references, line, conditional in ctx.pending_references:
        if not reads:
            return
        read = min(reads, key=lambda d: abs(d.span.line - line))
        added = [r for r in references if r != read.step.wavelength_nm
                 and r not in read.step.reference_nm]
        if added:
            read.step.reference_nm += added
            if conditional:
                read.step.warnings.append(
                    f"reference {', '.join(f'{r:g}' for r in added)} nm from the conditional "
                    f"sentence on line {line}: drop it if the reader has no second filter")
