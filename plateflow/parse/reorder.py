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

The wash passes live in :mod:`plateflow.parse.wash_passes`, the read passes in
:mod:`plateflow.parse.read_passes`; this module holds the others and :func:`finalize`,
which runs them all in their order.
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
from plateflow.parse.context import Draft, ParseContext, next_draft, previous_draft
from plateflow.parse.incubation import merge_split_waits
from plateflow.parse.merge_wells import merge_split_targets
from plateflow.parse.mixing_shakes import mixing_shakes
from plateflow.parse.prior_culture import drop_prior_culture
from plateflow.parse.read_emissions import luminescence_filters
from plateflow.parse.read_passes import (
    apply_pending_references,
    drop_placements,
    infer_read_modes,
    merge_reads,
    reorder_reads,
    steps_before_read,
)
from plateflow.parse.reagents import is_generic, reagent_key
from plateflow.parse.shaker_setting import apply_shaker_setting
from plateflow.parse.wash_cycles import fold_named_washes
from plateflow.parse.wash_definition import apply_wash_definition
from plateflow.parse.wash_passes import (
    absorb_removes,
    apply_wash_counts,
    fold_rinses,
    fold_wash_dispenses,
    merge_washes,
)
from plateflow.parse.wash_rounds import fold_wash_cycles
from plateflow.parse.wells import explicit_wells

_LIQUID = (DispenseStep, RemoveStep, WashStep, TransferStep)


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
                kept, gone = out[-1].step, step if out[-1].step is last else last
                if kept.within_s is None and gone.within_s is not None:
                    # "The antibody should be added no later than 5 min after ...": the
                    # restated addition's limit stays with the one it restates
                    kept.within_s, kept.within_of = gone.within_s, gone.within_of
                continue
        out.append(draft)
    return out


def _orphan_incubation(drafts: list[Draft], limit: int) -> int | None:
    """The first incubation with nothing in the wells (right after an emptying or a wash)."""
    for index in range(limit):
        if not isinstance(drafts[index].step, IncubateStep):
            continue
        before = previous_draft(drafts, index, skip=(LidStep, ShakeStep))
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


def drop_titles(drafts: list[Draft]) -> list[Draft]:
    """A step named by an item's title and then detailed in the same item is one step.

    "2. Wash the plate. 300 µl PBS/well, wash 3 times." is one wash of 3; "5. Add
    primary antibody. Add 100 µl of sample to the wells." is one dispense (the detail);
    "2. Blocking. Flick out the coating, add 200 µL blocking buffer ..." is one dispense
    (the detail may come after the emptying the item starts with).
    """
    out: list[Draft] = []
    for index, draft in enumerate(drafts):
        if draft.title:
            following = next_draft(drafts, index, skip=(LidStep, RemoveStep))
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
        before = previous_draft(drafts, index)
        if not (isinstance(step, RemoveStep) and step.volume_ul is not None
                and before is not None and isinstance(drafts[before].step, TransferStep)):
            continue
        transfer = drafts[before].step
        told = explicit_wells(draft.clause)
        # wells named outside the chain ("aspirated from wells A7 and B7", whose clause the
        # splitter ended at "A7"; the sentence names both) are still the wells emptied
        named = [w for w in told if w in transfer.targets] or (
            explicit_wells(draft.span.text) if told and draft.span else [])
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
        before = previous_draft(drafts, index)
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


def finalize(ctx: ParseContext, text: str) -> list[Draft]:
    """Run all passes in order; returns the final drafts."""
    drafts = drop_prior_culture(drop_titles(ctx.drafts), ctx)  # cells grown before the run
    drafts = target_serial_discards(drafts)
    drafts = fold_wash_cycles(drafts)
    drafts = fold_named_washes(fold_rinses(drafts))
    apply_volume_hints(drafts, ctx)
    drafts = fold_wash_dispenses(drafts)
    drafts = apply_wash_definition(drafts, ctx)  # "wash as described under 'Washing'"
    drafts = apply_wash_counts(drafts)
    drafts = fold_lids(drafts, ctx)
    drafts = absorb_removes(drafts)
    drafts = merge_washes(drafts)
    drafts = merge_split_waits(merge_restated(drafts))  # 'back in the incubator, 24 h'
    drafts = merge_reads(drop_placements(drafts))
    drafts = steps_before_read(reorder_reads(drafts, ctx), ctx)
    drafts = repair_trailing(drafts, ctx)
    drafts = absorb_removes(drafts)
    drafts = merge_washes(drafts)
    drafts = apply_order_notes(drafts, ctx)
    drafts = merge_split_targets(drafts)
    apply_pending_references(drafts, ctx)
    infer_read_modes(drafts, text)
    luminescence_filters(drafts)  # "luminescence at 460 nm": the emission filter, no reference
    apply_shaker_setting(drafts, text)
    drafts = mixing_shakes(drafts)  # "shaker 5' @ 500 rpm" / "inc RT 60'": a mix, then the wait
    for draft in drafts:
        if isinstance(draft.step, WashStep) and re.fullmatch(r"\s*", draft.step.reagent):
            draft.step.reagent = "wash buffer"
    return drafts
