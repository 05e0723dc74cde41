"""Passes over the draft steps once the whole text is read.

Texts describe one physical action in several sentences ("Add 300 µL wash buffer.
Dump out and pat dry. Repeat 3 more times"), unroll repeated washes, restate steps
and sometimes write them in an order the experiment cannot run.  These passes turn
the drafts into the steps the robot must do, and say so in a warning whenever they
change the order:

* a wash absorbs the emptying before it and the tapping-dry after it;
* wash liquid added and then removed is one wash; "repeat N more times" / "for a
  total of N" / "as before" set its count; identical consecutive washes merge;
* a lid put on before an incubation becomes that incubation's ``covered``;
* a restated dispense ("Add substrate to each plate") merges with the one before;
* a read written before the incubation that follows it is moved after it;
* plate steps written after the final read, when they contain a dispense and an
  earlier incubation has nothing in its wells, are moved to fill that gap.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    LidStep,
    ReadStep,
    RemoveStep,
    ShakeStep,
    TransferStep,
    WashStep,
)
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.merge_wells import merge_split_targets
from plateflow.parse.quantities import find_repeats
from plateflow.parse.reagents import is_generic, reagent_key
from plateflow.parse.steps import read_mode
from plateflow.parse.wells import explicit_wells

_LIQUID = (DispenseStep, RemoveStep, WashStep, TransferStep)


def _is_wash_liquid(step) -> bool:
    return isinstance(step, DispenseStep) and not step.from_layout and \
        "wash" in step.reagent.lower()


def _next(drafts: list[Draft], index: int, skip=(LidStep,)) -> int | None:
    for j in range(index + 1, len(drafts)):
        if not isinstance(drafts[j].step, skip):
            return j
    return None


def _previous(drafts: list[Draft], index: int, skip=(LidStep,)) -> int | None:
    for j in range(index - 1, -1, -1):
        if not isinstance(drafts[j].step, skip):
            return j
    return None


def fold_wash_dispenses(drafts: list[Draft]) -> list[Draft]:
    """Wash liquid added and then emptied (or repeated) is one wash."""
    out: list[Draft] = []
    skip_index: set[int] = set()
    for index, draft in enumerate(drafts):
        if index in skip_index:
            continue
        step = draft.step
        if _is_wash_liquid(step):
            following = _next(drafts, index)
            removes = following is not None and isinstance(drafts[following].step, RemoveStep)
            if removes or draft.total or draft.extra_repeats:
                wash = WashStep(repeats=1, volume_ul=step.volume_ul, reagent=step.reagent,
                                span=step.span, warnings=[w for w in step.warnings
                                                          if not w.startswith("no volume")])
                out.append(Draft(step=wash, span=draft.span, clause=draft.clause,
                                 plate_cue=True, total=draft.total,
                                 extra_repeats=draft.extra_repeats))
                if removes:
                    skip_index.add(following)
                    out[-1].total = out[-1].total or drafts[following].total
                    out[-1].extra_repeats += drafts[following].extra_repeats
                continue
        out.append(draft)
    return out


def apply_wash_counts(drafts: list[Draft]) -> list[Draft]:
    """"repeat ... for a total of N", "N more times", "as before"/"again"."""
    out: list[Draft] = []
    last_wash: WashStep | None = None
    for draft in drafts:
        step = draft.step
        if isinstance(step, RemoveStep) and (draft.total or draft.extra_repeats) and last_wash:
            # "dump out ... repeat 3 more times" attached to the emptying after a wash
            if draft.total:
                last_wash.repeats = draft.total
            last_wash.repeats += draft.extra_repeats
        if not isinstance(step, WashStep):
            out.append(draft)
            continue
        if draft.inherit and last_wash is not None and not find_repeats(draft.clause):
            step.repeats = last_wash.repeats
        if draft.inherit and last_wash is not None and step.soak_s is None:
            step.soak_s = last_wash.soak_s
        if last_wash is not None and not draft.detail:
            if step.volume_ul is None and last_wash.volume_ul is not None:
                step.volume_ul = last_wash.volume_ul
                step.warnings.append("volume not stated: using the previous wash's volume")
            if not draft.named:
                step.reagent = last_wash.reagent
        if draft.total:
            step.repeats = draft.total
        step.repeats += draft.extra_repeats
        if draft.more and last_wash is not None and out and out[-1].step is last_wash:
            last_wash.repeats += draft.more
            continue
        out.append(draft)
        last_wash = step
    return out


def fold_lids(drafts: list[Draft], ctx: ParseContext) -> list[Draft]:
    """A lid put on before an incubation is that incubation's ``covered``."""
    out: list[Draft] = []
    index = 0
    while index < len(drafts):
        draft = drafts[index]
        step = draft.step
        if isinstance(step, LidStep) and step.action == "on":
            target = None
            for j in range(index + 1, len(drafts)):
                other = drafts[j].step
                if isinstance(other, IncubateStep):
                    target = other
                    break
                if not isinstance(other, ShakeStep | LidStep):
                    break
            if target is not None:
                target.covered = True
                index += 1
                continue
            off = next((j for j in range(index + 1, len(drafts))
                        if isinstance(drafts[j].step, LidStep)), None)
            between = drafts[index + 1:off] if off is not None else drafts[index + 1:]
            if off is not None and drafts[off].step.action == "off" and all(
                    isinstance(d.step, ShakeStep | IncubateStep | ReadStep) for d in between):
                out.append(draft)
                index += 1
                continue
            ctx.warn(f"line {draft.span.line}: lid step dropped: liquid steps follow before "
                     "the lid comes off")
            index += 1
            continue
        if isinstance(step, LidStep) and step.action == "off":
            opened = [d for d in out if isinstance(d.step, LidStep)]
            if opened and opened[-1].step.action == "on":
                out.append(draft)
            index += 1
            continue
        out.append(draft)
        index += 1
    return out


def absorb_removes(drafts: list[Draft]) -> list[Draft]:
    """A wash empties the wells first and leaves them empty: no separate remove around it."""
    out: list[Draft] = []
    for index, draft in enumerate(drafts):
        if isinstance(draft.step, RemoveStep):
            following = _next(drafts, index)
            if following is not None and isinstance(drafts[following].step, WashStep | RemoveStep):
                continue
            before = _previous(out, len(out)) if out else None
            if before is not None and isinstance(out[before].step, WashStep):
                continue
        out.append(draft)
    return out


def merge_washes(drafts: list[Draft]) -> list[Draft]:
    """Consecutive washes with one liquid and one volume are one wash with summed repeats."""
    out: list[Draft] = []
    for draft in drafts:
        step = draft.step
        if isinstance(step, WashStep) and draft.detail and out and isinstance(out[-1].step,
                                                                              WashStep):
            last = out[-1].step
            last.volume_ul = last.volume_ul if last.volume_ul is not None else step.volume_ul
            if draft.named and not out[-1].named:
                last.reagent = step.reagent
                out[-1].named = True
            continue
        if isinstance(step, WashStep) and out and isinstance(out[-1].step, WashStep):
            last = out[-1].step
            same_liquid = (reagent_key(last.reagent) == reagent_key(step.reagent)
                           or not draft.named or not out[-1].named)
            same_volume = last.volume_ul is None or step.volume_ul is None or \
                last.volume_ul == step.volume_ul
            if same_liquid and same_volume:
                last.repeats += step.repeats
                if last.volume_ul is None:
                    last.volume_ul = step.volume_ul
                if not out[-1].named and draft.named:
                    last.reagent = step.reagent
                    out[-1].named = True
                continue
        out.append(draft)
    return out


def merge_restated(drafts: list[Draft]) -> list[Draft]:
    """"Coat with X." + "Add 100 µL of X solution." (one without a volume) is one dispense."""
    out: list[Draft] = []
    for draft in drafts:
        step = draft.step
        if isinstance(step, DispenseStep) and out and isinstance(out[-1].step, DispenseStep):
            last = out[-1].step
            same = reagent_key(last.reagent) == reagent_key(step.reagent) or (
                is_generic(step.reagent) and step.volume_ul is None)
            if same and last.from_layout == step.from_layout and (
                    last.volume_ul is None or step.volume_ul is None):
                if last.volume_ul is None:
                    out[-1] = draft
                    step.warnings = [w for w in step.warnings if w not in last.warnings] + [
                        w for w in last.warnings if not w.startswith("no volume")]
                continue
        out.append(draft)
    return out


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
                last.warnings = [w for w in last.warnings if not (
                    w.startswith("no read wavelength") and last.wavelength_nm is not None)]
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


def _orphan_incubation(drafts: list[Draft], limit: int) -> int | None:
    """The first incubation with nothing in the wells (right after an emptying or a wash)."""
    for index in range(limit):
        if not isinstance(drafts[index].step, IncubateStep):
            continue
        before = _previous(drafts, index, skip=(LidStep, ShakeStep))
        if before is not None and isinstance(drafts[before].step, RemoveStep | WashStep):
            return index
    return None


def repair_trailing(drafts: list[Draft], ctx: ParseContext) -> list[Draft]:
    """Plate steps written after the final read: fill an empty incubation, or warn."""
    reads = [i for i, d in enumerate(drafts) if isinstance(d.step, ReadStep)]
    if not reads or reads[-1] == len(drafts) - 1:
        return drafts
    last_read = reads[-1]
    trailing = drafts[last_read + 1:]
    dispenses = [i for i, d in enumerate(trailing) if isinstance(d.step, DispenseStep)]
    orphan = _orphan_incubation(drafts, last_read)
    if not dispenses or orphan is None:
        lines = sorted({d.span.line for d in trailing})
        ctx.warn(f"{len(trailing)} plate step(s) come after the final read (line(s) "
                 f"{', '.join(map(str, lines))}); check the order of the protocol")
        return drafts
    cut = dispenses[-1] + 1
    before, after = trailing[:cut], trailing[cut:]
    for draft in trailing:
        draft.moved = True
        draft.step.warnings.append(
            f"moved before the incubation on line {drafts[orphan].span.line}: the text writes "
            "this step after the final read, where it cannot affect the result, and that "
            "incubation had nothing in its wells")
    ctx.warn(f"{len(trailing)} step(s) written after the final read were moved to the "
             f"incubation on line {drafts[orphan].span.line}, which had nothing in its wells")
    return (drafts[:orphan] + before + [drafts[orphan]] + after
            + drafts[orphan + 1:last_read + 1])


def _text_mode(text: str) -> str | None:
    """The read mode a whole text is about: the one its words name most often."""
    counts = {mode: len(regex.findall(text)) for mode, regex in _MODE_WORDS}
    best = max(counts, key=counts.__getitem__)
    return best if counts[best] else None


_MODE_WORDS = (
    ("fluorescence", re.compile(r"fluoresc|excitation|emission|\brfu\b", re.I)),
    ("luminescence", re.compile(r"lumines|luminometer|\brlu\b|lucifer|glow", re.I)),
    ("absorbance", re.compile(r"absorb|\bOD\s?\d{3}|optical\s+density|colou?rimetric", re.I)),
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


def drop_titles(drafts: list[Draft]) -> list[Draft]:
    """A step named by an item's title and then detailed in the same item is one step.

    "2. Wash the plate. 300 µl PBS/well, wash 3 times." is one wash of 3; "5. Add
    primary antibody. Add 100 µl of sample to the wells." is one dispense (the detail).
    """
    out: list[Draft] = []
    for index, draft in enumerate(drafts):
        if draft.title:
            following = _next(drafts, index)
            if following is not None and drafts[following].block == draft.block and \
                    drafts[following].step.op == draft.step.op and not drafts[following].title:
                continue
        out.append(draft)
    return out


def target_serial_discards(drafts: list[Draft]) -> list[Draft]:
    """ "Discard 100 µL from the last wells" after a serial dilution empties those wells only.

    The last wells of an in-plate dilution series give their surplus to waste so that
    every standard holds the same volume: a remove of that volume from the chain's
    final wells (named, or the transfer's last targets), not an emptying of the plate.
    """
    for index, draft in enumerate(drafts):
        step = draft.step
        before = _previous(drafts, index)
        if not (isinstance(step, RemoveStep) and step.volume_ul is not None
                and before is not None and isinstance(drafts[before].step, TransferStep)):
            continue
        transfer = drafts[before].step
        named = [w for w in explicit_wells(draft.clause) if w in transfer.targets]
        width = _chain_width(transfer)
        last = named or (transfer.targets[-width:] if width else [])
        if last:
            step.target = last
            step.warnings.append(f"the dilution series' surplus leaves wells {', '.join(last)}")
    return drafts


def _chain_width(transfer: TransferStep) -> int:
    """How many wells each step of a serial chain moves at once (2 for A1/A2 -> B1/B2)."""
    sources = transfer.sources
    for width in range(1, len(sources) + 1):
        if sources[width:] == transfer.targets[:len(sources) - width]:
            return width
    return len(transfer.targets)


_RINSE_LIQUID = re.compile(r"\b(?:pbs|tbs|saline|buffer|water|h2o|wash)\b", re.I)


def fold_rinses(drafts: list[Draft]) -> list[Draft]:
    """ "Add 50 µL PBS ... and then remove it" in one sentence is a wash with that liquid."""
    out: list[Draft] = []
    skip: set[int] = set()
    for index, draft in enumerate(drafts):
        if index in skip:
            continue
        step = draft.step
        following = _next(drafts, index)
        if isinstance(step, DispenseStep) and not step.from_layout and following is not None \
                and isinstance(drafts[following].step, RemoveStep) \
                and drafts[following].span.start == draft.span.start \
                and _RINSE_LIQUID.search(step.reagent):
            wash = WashStep(repeats=1, volume_ul=step.volume_ul, reagent=step.reagent,
                            span=step.span, warnings=list(step.warnings))
            out.append(Draft(step=wash, span=draft.span, clause=draft.clause, plate_cue=True,
                             block=draft.block))
            skip.add(following)
            continue
        out.append(draft)
    return out


def apply_volume_hints(drafts: list[Draft], ctx: ParseContext) -> None:
    """A dispense without a volume takes the per-well volume stated with its reagent elsewhere."""
    for draft in drafts:
        step = draft.step
        if isinstance(step, DispenseStep) and step.volume_ul is None:
            hint = ctx.volume_hints.get(reagent_key(step.reagent))
            if hint is not None:
                step.volume_ul = hint[0]
                step.warnings = [w for w in step.warnings if not w.startswith("no volume")]
                step.warnings.append(f"volume {hint[0]:g} µL per well taken from line {hint[1]}, "
                                     f"where the text states it for {step.reagent}")


def apply_order_notes(drafts: list[Draft], ctx: ParseContext) -> list[Draft]:
    """A note "incubate 15 min before adding the stop solution" puts that wait in place.

    The wait goes right before the first dispense of the named liquid unless the text
    already has an incubation there (which then gets the note's time if it had none).
    """
    for wait, what, span in ctx.order_notes:
        key = reagent_key(what)
        if not key:
            continue
        index = next((i for i, d in enumerate(drafts) if isinstance(d.step, DispenseStep)
                      and (key in reagent_key(d.step.reagent)
                           or reagent_key(d.step.reagent) in key)), None)
        if index is None:
            continue
        before = _previous(drafts, index)
        if before is not None and isinstance(drafts[before].step, IncubateStep):
            existing = drafts[before].step
            if existing.duration_s is None:
                existing.duration_s = wait.duration_s
                existing.warnings = [w for w in existing.warnings if "no incubation time" not in w]
                existing.warnings.append(f"time taken from the note on line {span.line}")
            continue
        wait.span = span
        wait.warnings.append(f"from the note on line {span.line}: the text orders this wait "
                             f"before the {drafts[index].step.reagent}")
        ctx.warn(f"line {span.line}: the note's wait was put before the "
                 f"{drafts[index].step.reagent} on line {drafts[index].span.line}")
        drafts = drafts[:index] + [Draft(step=wait, span=span, clause=span.text,
                                         block=drafts[index].block)] + drafts[index:]
    return drafts


def apply_pending_references(drafts: list[Draft], ctx: ParseContext) -> None:
    """Reference wavelengths from a conditional sentence join the read nearest to it."""
    reads = [d for d in drafts if isinstance(d.step, ReadStep) and d.step.mode == "absorbance"]
    for references, line in ctx.pending_references:
        if not reads:
            return
        read = min(reads, key=lambda d: abs(d.span.line - line))
        added = [r for r in references if r != read.step.wavelength_nm
                 and r not in read.step.reference_nm]
        if added:
            read.step.reference_nm += added
            read.step.warnings.append(
                f"reference {', '.join(f'{r:g}' for r in added)} nm from the conditional "
                f"sentence on line {line}: drop it if the reader has no second filter")


def finalize(ctx: ParseContext, text: str) -> list[Draft]:
    """Run all passes in order; returns the final drafts."""
    drafts = drop_titles(ctx.drafts)
    drafts = target_serial_discards(drafts)
    drafts = fold_rinses(drafts)
    apply_volume_hints(drafts, ctx)
    drafts = fold_wash_dispenses(drafts)
    drafts = apply_wash_counts(drafts)
    drafts = fold_lids(drafts, ctx)
    drafts = absorb_removes(drafts)
    drafts = merge_washes(drafts)
    drafts = merge_restated(drafts)
    drafts = merge_reads(drafts)
    drafts = reorder_reads(drafts, ctx)
    drafts = repair_trailing(drafts, ctx)
    drafts = absorb_removes(drafts)
    drafts = merge_washes(drafts)
    drafts = apply_order_notes(drafts, ctx)
    drafts = merge_split_targets(drafts)
    apply_pending_references(drafts, ctx)
    infer_read_modes(drafts, text)
    for draft in drafts:
        if isinstance(draft.step, WashStep) and re.fullmatch(r"\s*", draft.step.reagent):
            draft.step.reagent = "wash buffer"
    return drafts
