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

The start such a source plate has ("plate seeded yesterday, cells in all 96 wells") is that
plate's, not the run plate's: :func:`source_plate_starts` leaves it out with a warning.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.plate_start import PlateStart
from plateflow.model.protocol import DispenseStep
from plateflow.parse.lexicons import lexicon
from plateflow.parse.plate_moves import FROM_WORDS, TO_WORDS, plate_move
from plateflow.parse.plates import _display, mentions, plate_aliases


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
    words = _words()[0]
    move = plate_move(sentence, found, "")
    if move is None or not move.source:
        # "from every well into the corresponding well of a new plate": only the plate the
        # liquid goes to is named; the one it comes from is the plate in use
        named = [m for m in found if m.key != "same"]
        if len(named) == 1 and words.search(sentence) and FROM_WORDS.search(
                sentence, 0, named[0].start) and TO_WORDS.search(sentence, 0, named[0].start):
            return "plate in use"
        return None
    if move.source == move.target:
        return None
    name = _name(move.source)
    if words.search(sentence) or _own(name):
        return name
    return None


def mark_per_well_moves(drafts: list) -> None:
    """Set ``per_well_from`` on each dispense whose source sentence is such a move."""
    for draft in drafts:
        step = draft.step
        if not isinstance(step, DispenseStep) or step.span is None or step.per_well_from:
            continue
        text = step.span.text
        if not FROM_WORDS.search(text) and not _words()[0].search(text):
            continue  # (cheap: a move names its source, or says it is one to one)
        source = per_well_source(text)
        if source is not None:
            step.per_well_from = source


def _name(key: str) -> str:
    """The plate as a step names it ("PP-plate": "Pp plate")."""
    return re.sub(r"-\s+", " ", _display(key))


def _own(name: str) -> bool:
    """The plate holds its own material (cells): each well's liquid exists only there."""
    return name.rsplit(" ", 1)[0].lower() in _words()[1]


def source_plate_starts(drafts: list, starts: list[PlateStart]
                        ) -> tuple[list[PlateStart], list[str]]:
    """The plate starts that stay the run plate's, and a warning for each one left out.

    A start that names the source plate of a move well to well ("plate seeded yesterday ...,
    96w TC plate (cell plate)"), or that has cells on the bottom when that source is a plate
    of cells, is that plate's: the plate the liquid goes to starts empty.
    """
    sources = {d.step.per_well_from for d in drafts
               if isinstance(d.step, DispenseStep) and d.step.per_well_from}
    if not sources or not starts:
        return starts, []
    kept: list[PlateStart] = []
    notes: list[str] = []
    for start in starts:
        aliases = plate_aliases(start.text)
        named = {_name(aliases.get(m.key, m.key)) for m in mentions(start.text)
                 if m.key not in ("", "same")}
        # what stays on the bottom of a start that is no coating: its cells
        cells = bool(start.on) and start.how != "coated"
        source = next((s for s in sorted(sources) if s in named or (cells and _own(s))), None)
        if source is None:
            kept.append(start)
            continue
        where = f"line {start.line}: " if start.line else ""
        notes.append(f"{where}the plate start '{' '.join(start.text.split())[:80]}' is the "
                     f"{source}'s, the source of a transfer well to well: the plate the "
                     "liquid goes to starts empty")
    return kept, notes
