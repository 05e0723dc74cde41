"""Mixing by pipetting: cycles in the wells a dispense just filled, with the same tip.

"Add 50 µL X to each well and mix by pipetting up and down 3 times", "Mix gently by
pipetting." after a dispense: the dispense (or transfer) mixes its wells
(``mix_cycles``); it is not a shake of the plate.  The words are in
``lexicon/mixing.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import DispenseStep, ShakeStep, TransferStep
from plateflow.model.quantities import resolve
from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.context import ParseContext
from plateflow.parse.gate import Gated, gated, phrase_needles
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_repeats
from plateflow.parse.serial_dilution import mix_volume

_GAP = r"[\s-]+"  # words of a phrase stand apart by spaces or hyphens


@cache
def _lexicon() -> tuple[Gated, int]:
    data = lexicon("mixing.yaml")
    verbs, means, alone = (phrase_alternation(data[k], gap=_GAP)
                           for k in ("verbs", "means", "alone"))
    pattern = gated(
        rf"(?<!\w)(?:(?:{verbs})(?!\w)[^.;]{{0,40}}?(?<!\w)(?:{means})(?!\w)|(?:{alone})(?!\w))",
        phrase_needles(data["verbs"] + data["alone"]), re.I)
    return pattern, int(data["default_cycles"])


_DENIED = lazy_re(r"\s*(?:\?|[-–,:]?\s*(?:no|not|never)\b)", re.I)
_NOT_BEFORE = lazy_re(r"\b(?:not|never|no|avoid|without|instead\s+of)\b[\w\s]*$", re.I)


_COUNTED_MIX = gated(
    r"(?<!\w)mix(?:es|ed|ing)?\s+(?:(?:the\s+)?(?:wells?|contents?|solution|it|them)\s+)?"
    r"\d+(?:\s*[-–]\s*\d+)?\s*(?:times|x)(?!\w)|"
    r"(?<![\w.,])(?P<n>\d{1,2})\s+(?:mixes|mix(?:ing)?\s+cycles)\b", ("mix",), re.I)
"""A mix counted in cycles: "mix 5 times", "mix the wells 3x", a robot's "3 mixes of 100 µL"."""
_NOT_PIPETTE = gated(r"shak|vortex|orbital|\brpm\b|invert|inversion|tap|swirl|rock|"
                     r"plate\s+mixer|thermomixer",
                     ("shak", "vortex", "orbital", "rpm", "inver", "tap", "swirl", "rock",
                      "thermomixer"), re.I, probes=(r"plate\s+mixer",))


def pipette_mixing(text: str) -> re.Match[str] | None:
    """Where ``text`` says to mix by pipetting, or None.

    Besides the lexicon's phrases, a mix counted in cycles ("..., mix 5 times") in a
    sentence that names no shaker, vortex or tapping is pipette mixing: a plate shake is
    stated by its time and speed, never by a count.
    """
    found = _lexicon()[0].search(text)
    if found is None and not _NOT_PIPETTE.search(text):
        found = _COUNTED_MIX.search(text)
    return found


def mix_after_dispense(ctx: ParseContext, text: str, start: int) -> None:
    """Give the dispense (or transfer) of this sentence, else of the step before, the
    pipette mixing that the sentence at ``start`` states; drop a shake read from it."""
    found = pipette_mixing(text)
    if found is None or _DENIED.match(text, found.end()) or _NOT_BEFORE.search(
            text, max(0, found.start() - 12), found.start()):
        return  # "pipette up and down? no - shake the plate", "do not mix by pipetting"
    here = ctx.drafts_at(start)
    for draft in [d for d in here if isinstance(d.step, ShakeStep)]:
        if pipette_mixing(draft.clause):
            ctx.remove_draft(draft)  # "mix by pipetting" is no shake of the plate
    pours = [d for d in here if isinstance(d.step, DispenseStep | TransferStep)]
    if not pours and ctx.drafts and isinstance(ctx.drafts[-1].step, DispenseStep | TransferStep):
        pours = [ctx.drafts[-1]]  # "Mix by pipetting up and down." after "Add ..."
    if not pours:
        return
    step = pours[-1].step
    if step.mix_volume_ul is None:
        step.mix_volume_ul = mix_volume(text[found.start():])  # "mix 5 times with 40 µL"
    if step.mix_cycles:
        return  # the builder read the count already ("transfer ..., mix 5 times")
    counts = [h for h in find_repeats(text[found.start():]) if h.role in {"plain", ""}]
    cycles = int(resolve(counts[0].value) or 0) if counts else 0
    if cycles <= 0 and (said := found.groupdict().get("n")):
        cycles = int(said)  # "3 mixes of 100 µL": the count stands before the noun
    if cycles <= 0:
        cycles = _lexicon()[1]
        step.warnings.append(f"mixing by pipetting: the number of cycles is not stated; "
                             f"{cycles} assumed")
    step.mix_cycles = cycles
