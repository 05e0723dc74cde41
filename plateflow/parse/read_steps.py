"""Builder of the reads: one read clause -> a read step (mode, main and reference
wavelengths, excitation/emission, reader temperature).

:func:`read_mode` is also what a read with no mode word looks for in the text around it
(:mod:`plateflow.parse.read_passes`).  The other builders are in
:mod:`plateflow.parse.steps`, which re-exports these.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import ReadStep
from plateflow.model.quantities import resolve
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_wavelengths
from plateflow.parse.reader_temperature import reader_temperature
from plateflow.parse.wavelengths import RANGE_GAP

_FLUORESCENCE = lazy_re(r"fluoresc|excitation|emission|\bex\s*/\s*em\b|\brfu\b|"
                           r"luminex|bio-?plex|magpix|flexmap|\bxmap\b|\bmfi\b", re.I)
"""Bead-array analyzers (Luminex, Bio-Plex, MAGPIX) read fluorescence."""


_LUMINESCENCE = lazy_re(r"lumines|luminometer|\brlu\b|chemilumin|glow|lucifer|nanoluc|bret\b",
                        re.I)


_ABSORBANCE = lazy_re(r"absorb|abosorb|absorp|\bOD\b|optical\s+density|colou?rimetric|"
                         r"(?<![A-Za-z])A\d{3}\b|spectrophotomet", re.I)


_EX_EM_PAIR = lazy_re(r"(?<![\d.])(\d{3})\s*(?:nm)?\s*/\s*(\d{3})\s*nm\b")


_FLUORESCENCE_WORD = lazy_re(r"fluoresc|excitation|\bex\s*/\s*em\b|\brfu\b|\bfret\b|"
                             r"\bhtrf\b", re.I)
"""What names fluorescence itself: an emission filter alone may be a luminescence read's
("donor luminescence, 450 nm emission" in a BRET assay)."""


_ALPHA = lazy_re(r"\balpha(?:lisa|screen|plex)?\b(?!\s*[-‐]?\s*(?:tubulin|actin|synuclein|"
                 r"amylase|helix|\d))", re.I)
"""AlphaLISA/AlphaScreen beads: a 680 nm laser excites, the signal read is luminescence
(singlet-oxygen chemiluminescence), whatever excitation wording comes with it."""


def read_mode(text: str) -> str | None:
    """The reader mode a text names, or None when it names none."""
    if _ALPHA.search(text):
        return "luminescence"
    if _FLUORESCENCE.search(text):
        if _LUMINESCENCE.search(text) and not _FLUORESCENCE_WORD.search(text):
            return "luminescence"
        return "fluorescence"
    if _LUMINESCENCE.search(text):
        return "luminescence"
    if _ABSORBANCE.search(text):
        return "absorbance"
    return None


_TOLERANCE = lazy_re(
    r"\b(?:acceptable|accepted|also\s+(?:works?|fine|ok|possible|suitable)|(?:will|would)\s+"
    r"(?:also\s+)?work|(?:may|can)\s+(?:also\s+)?be\s+used|alternatively|instead|any\s+"
    r"(?:filter|wavelength)|filters?\s+(?:between|from))\b", re.I)
"""Words that make a wavelength an allowed alternative of the read's own ("650-750 nm
acceptable", "540-590 nm filters also work", "any filter from 570 to 610 nm may be used")."""


def _without_bands(clause: str, primary: list) -> list:
    """The read's wavelengths without a band of allowed alternatives: a range around the
    main one ("750 nm (650-750 nm acceptable)") or wavelengths said to be acceptable too,
    which are no reference to subtract."""
    if len(primary) < 2:
        return primary
    main = float(resolve(primary[0].value) or 0)
    kept = primary[:1]
    index = 1
    while index < len(primary):
        hit = primary[index]
        after = primary[index + 1] if index + 1 < len(primary) else None
        low = float(resolve(hit.value) or 0)
        if after is not None and RANGE_GAP.match(clause[hit.end:after.start]) and (
                low <= main <= float(resolve(after.value) or 0)):
            index += 2  # the band around the main wavelength
            continue
        close = clause.find(")", hit.end)
        tail = clause[hit.end:close if close >= 0 else hit.end + 60]
        if not _TOLERANCE.search(clause[max(0, hit.start - 30):hit.start] + " " + tail):
            kept.append(hit)
        index += 1
    return kept


def build_read(clause: str) -> tuple[ReadStep, bool]:
    """Measure: mode, main and reference wavelengths, excitation/emission.

    Returns the step and whether the clause named its mode.
    """
    hits = find_wavelengths(clause)
    mode = read_mode(clause)
    primary = _without_bands(clause, [h for h in hits if h.role == ""])
    references = [float(resolve(h.value) or 0) for h in hits if h.role == "reference"]
    excitation = next((h for h in hits if h.role == "excitation"), None)
    emission = next((h for h in hits if h.role == "emission"), None)
    if mode is None and (excitation or emission):
        mode = "fluorescence"
    pair = _EX_EM_PAIR.search(clause)
    if mode == "fluorescence" and not (excitation or emission) and pair:
        # "record fluorescence at 560/590 nm": excitation / emission
        ex_value, em_value = float(pair.group(1)), float(pair.group(2))
        primary = [h for h in primary if float(resolve(h.value) or 0) not in {ex_value, em_value}]
        references = []
    else:
        ex_value = em_value = None
    wavelength = primary[0].value if primary else None
    references += [float(resolve(h.value) or 0) for h in primary[1:]]
    if wavelength is None and references:
        wavelength = references.pop(0)
    main = resolve(wavelength)
    references = [r for i, r in enumerate(references) if r != main and r not in references[:i]]
    warnings = []
    if mode in (None, "absorbance") and wavelength is None and not (excitation or emission):
        warnings.append("no read wavelength stated")
    step = ReadStep(
        mode=mode or "absorbance",
        wavelength_nm=wavelength if mode != "fluorescence" else None,
        reference_nm=references if mode != "fluorescence" else [],
        excitation_nm=float(resolve(excitation.value) or 0) if excitation else ex_value,
        emission_nm=float(resolve(emission.value) or 0) if emission else em_value,
        temperature_c=reader_temperature(clause),
        warnings=warnings,
    )
    # "measure the donor emission at 460 nm": an emission filter alone names no mode (a BRET
    # read's filters are luminescence); the text around the read decides (read_passes)
    weak = step.mode == "fluorescence" and excitation is None and ex_value is None and \
        not _FLUORESCENCE_WORD.search(clause)
    return step, mode is not None and not weak
