"""Moves between plates that keep each well's liquid apart (``DispenseStep.per_well_from``).

"Transfer 50 µL of supernatant from every assay well of the cell plate (B2-G11) to the same
well of the assay plate", "move 20 µL of each dilution into the corresponding wells of the
ELISA plate", "stamp 5 µL of the compound plate onto the assay plate": each source well
goes to its twin.  The reader makes such a sentence the destination plate's dispense (of
the layout's liquids, or of one named liquid); this pass records on the step which plate its
wells come from, so that the validator can say the run does not hold that plate
(:mod:`plateflow.validate.plate_transfer`) instead of pooling replicate wells silently.

A move is one to one when its sentence says so (``per_well`` words of
``lexicon/plates.yaml``) or when its source is a plate of cells (``own_material``): a
culture's supernatant exists only in its own well.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import DispenseStep
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.plate_moves import plate_move
from plateflow.parse.plates import _display, mentions

_FROM = lazy_re(r"\b(?:from|out\s+of)\b", re.I)
_TO = lazy_re(r"\b(?:to|into|onto)\b", re.I)


@cache
def _words() -> tuple[re.Pattern[str], frozenset[str]]:
    table = lexicon("plates.yaml")
    phrases = sorted((str(p).lower() for p in table["per_well"]), key=len, reverse=True)
    pattern = re.compile(r"\b(?:" + "|".join(
        r"[\s-]+".join(re.escape(w) for w in re.split(r"[\s-]+", p)) for p in phrases)
        + r")\b", re.I)
    return pattern, frozenset(str(w).lower() for w in table["own_material"])


def per_well_source(sentence: str) -> str | None:
    """The plate (as a step names it: "cell plate") whose wells ``sentence`` moves one to
    one into another plate, or None when it moves no liquid between plates that way."""
    found = mentions(sentence)
    words, own = _words()
    move = plate_move(sentence, found, "")
    if move is None or not move.source:
        # "from every well into the corresponding well of a new plate": only the plate the
        # liquid goes to is named; the one it comes from is the plate in use
        named = [m for m in found if m.key != "same"]
        if len(named) == 1 and words.search(sentence) and _FROM.search(
                sentence, 0, named[0].start) and _TO.search(sentence, 0, named[0].start):
            return "plate in use"
        return None
    if move.source == move.target:
        return None
    name = re.sub(r"-\s+", " ", _display(move.source))  # ("PP-plate": "Pp plate")
    if words.search(sentence) or name.rsplit(" ", 1)[0].lower() in own:
        return name
    return None


def mark_per_well_moves(drafts: list) -> None:
    """Set ``per_well_from`` on each dispense whose source sentence is such a move."""
    for draft in drafts:
        step = draft.step
        if not isinstance(step, DispenseStep) or step.span is None or step.per_well_from:
            continue
        text = step.span.text
        if not _FROM.search(text) and not _words()[0].search(text):
            continue  # (cheap: a move names its source, or says it is one to one)
        source = per_well_source(text)
        if source is not None:
            step.per_well_from = source
