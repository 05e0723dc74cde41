"""The sample plate's colour (clear, black, white) and the labware that goes with it.

The colour comes from what the protocol or layout says about the plate (the words of
``plate_colours.yaml``: "a black 96-well plate"), else from the run's reads (fluorescence
in a black plate, luminescence in a white one).  A platform's ``backend.plate_colours``
maps a colour to the labware to load for it; where the vendor's definition is the same
for every colour (Opentrons' ``corning_96_wellplate_360ul_flat`` is Corning's clear,
solid black and solid white flat plates alike) only the label changes, so that the deck
map and the Opentrons App tell the user which plate to put there.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from plateflow.model.backend import BackendSpec, LabwarePlacement
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import ReadStep, StructuredProtocol
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.yamlio import safe_load

TABLE = Path(__file__).resolve().parent / "plate_colours.yaml"


@dataclass(frozen=True)
class PlateColour:
    """A plate colour and why plateflow thinks so (for the deck map's line)."""

    colour: str  # "clear", "black" or "white"
    reason: str


@lru_cache(maxsize=1)
def _table() -> tuple[list[tuple[str, re.Pattern[str]]], dict[str, str]]:
    data = safe_load(TABLE.read_text(encoding="utf-8"))
    nouns = "|".join(re.escape(n) for n in sorted(data["nouns"], key=len, reverse=True))
    gap = int(data["between_words"])
    found = []
    for colour, words in data["colours"].items():
        names = "|".join(re.escape(w) for w in sorted(words, key=len, reverse=True))
        # the colour word, up to ``gap`` words (96-well, clear-bottom, ...), the noun
        found.append((colour, re_compile(
            rf"\b(?:{names})\b(?:[\s,]+[\w-]+){{0,{gap}}}?[\s,]+(?:{nouns})\b", re.I)))
    return found, dict(data["by_read"])


def _texts(protocol: StructuredProtocol, layout: PlateLayout) -> list[str]:
    texts = [protocol.kit_title, layout.name or ""]
    texts += [m.text for m in protocol.manual]
    texts += [s.span.text for s in protocol.instrument if s.span is not None]
    return [t for t in texts if t]


def plate_colour(protocol: StructuredProtocol, layout: PlateLayout) -> PlateColour:
    """The sample plate's colour: as the text says it, else as the reads imply."""
    patterns, by_read = _table()
    for text in _texts(protocol, layout):
        for colour, pattern in patterns:
            match = pattern.search(text)
            if match:
                return PlateColour(colour, f"the protocol says \"{match.group(0)}\"")
    for step in protocol.instrument:
        if isinstance(step, ReadStep) and step.mode in by_read:
            colour = by_read[step.mode]
            return PlateColour(colour, f"a {step.mode} read is done in a {colour} plate")
    return PlateColour("clear", "")


def plate_labware(backend: BackendSpec, protocol: StructuredProtocol,
                  layout: PlateLayout) -> LabwarePlacement:
    """The sample plate's labware for this run: the platform's plate of this size, with
    the colour's own load name and label where ``backend.plate_colours`` gives them."""
    size = layout.plate.size
    plate = backend.plates[size]
    colour = plate_colour(protocol, layout)
    special = backend.plate_colours.get(colour.colour, {}).get(size)
    if special is None:
        return plate
    return plate.model_copy(update={
        "load_name": special.load_name, "label": special.label or plate.label,
        "well_capacity_ul": special.well_capacity_ul or plate.well_capacity_ul})
