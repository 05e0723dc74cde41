"""A MANUAL item's section (reagent preparation, plate setup, standards and samples,
reservoir loading) and the quantities it states, kept with it so that nothing it says is
lost."""

from __future__ import annotations

from plateflow.model.protocol import StatedQuantity
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_durations, find_temperatures, find_volumes
from plateflow.parse.reagents import SAMPLE_WORDS
from plateflow.parse.well_states import states_well_contents

_CONCENTRATION = lazy_re(
    r"(?<![\d.,])\d[\d.,]*\s*(?:[-–]\s*\d[\d.,]*\s*)?(?:[munpfµμ]?g|[munpµμ]?M|U|IU|EU)\s*/\s*"
    r"[munpµμ]?[lL]\b")
"""A concentration ("10 µg/mL"); entered only at the start of a number (a run of digits is
scanned once, not once per digit)."""
_DILUTION = lazy_re(r"\b1\s*:\s*[\d,]+\b|\b\d+(?:\.\d+)?[- ]fold\b|\b1/\d{2,}\b")


def _quantities(text: str) -> list[StatedQuantity]:
    found: list[StatedQuantity] = []
    for hit in find_volumes(text):
        found.append(StatedQuantity(kind="volume", text=hit.text, value=hit.value, unit="µL"))
    for hit in find_durations(text):
        found.append(StatedQuantity(kind="duration", text=hit.text, value=hit.value, unit="s"))
    for hit in find_temperatures(text):
        found.append(StatedQuantity(kind="temperature", text=hit.text, value=hit.value,
                                    unit="°C"))
    for match in _CONCENTRATION.finditer(text):
        found.append(StatedQuantity(kind="concentration", text=match.group(0)))
    for match in _DILUTION.finditer(text):
        found.append(StatedQuantity(kind="dilution", text=match.group(0)))
    return found


_PLATE_SETUP = gated(r"\bstrips?\b|\bpouch\b|plate\s+holder|plate\s+layout|plate\s+map|"
                     r"\bassign\b|\bframe\b|\bdesiccant\b",
                     ("strip", "pouch", "holder", "layout", "map", "assign", "frame", "desiccant"))


_SERIES_WORDS = lazy_re(r"serial|curve|calibra")


def _manual_section(text: str, verb: str) -> str:
    low = text.lower()
    if "reservoir" in low or "trough" in low:
        return "reservoir loading"
    if _PLATE_SETUP.search(low) or states_well_contents(text):
        return "plate setup"
    if SAMPLE_WORDS.search(low) or _SERIES_WORDS.search(low):
        return "standard and sample preparation"
    if verb in {"dilute", "prepare", "reconstitute", "make", "thaw", "bring", "equilibrate",
                "warm", "dissolve", "combine", "mix", "vortex", "label", "aliquot", "add",
                "pipette", "take", "remove", "transfer", "incubate", "centrifuge", "spin",
                "store", "keep", "allow", "let", "use", "prewarm", "pre-warm", "cool"}:
        return "reagent preparation"
    return "other"
