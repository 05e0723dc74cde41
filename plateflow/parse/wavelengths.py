"""Wavelengths in protocol text (``450 nm``, ``OD450``, ``Ex/Em 485/535 nm``), in nm, with the
role each plays (excitation, emission, reference).
"""

from __future__ import annotations

import re
from functools import cache, lru_cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantity_hits import Found

# A cheap test that a clause may name a wavelength; the full patterns are costly.
_WAVELENGTH_HINT = lazy_re(r"nm|nanomet|OD|(?<![A-Za-z])A\d|Abs|ref|corr|ex|em", re.I)


# --- wavelengths ------------------------------------------------------------------------------

_WL = r"\d{3,4}(?:\.\d+)?"
"""A wavelength in nm: three digits, or four ("1200 nm": beyond most readers, and stated, so
it reaches the reader's limit that refuses it instead of vanishing)."""
_WL_LIST_RE = lazy_re(
    rf"(?<![\w.])(?P<list>{_WL}(?:\s*(?:nm)?\s*(?:,|/|and|or|&|\+|-|–)\s*{_WL})*)"
    r"(?:\s*±\s*\d{1,2})?\s*"
    r"(?:nm|nanomet(?:er|re)s?)(?![A-Za-z])"
)
_WL_OD_RE = lazy_re(
    r"(?<![A-Za-z])(?:(?:OD|Abs\.?)\s?|A)(?P<n>\d{3})(?!\d|\.\d)"
    r"(?!\s*(?:[µμumn]?[lL]\b|%|[mµu]g\b))"
)
@cache
def _cell_lines() -> frozenset[str]:
    """Cell lines named like an absorbance (``lexicon/cell_lines.yaml``)."""
    table = lexicon("cell_lines.yaml")
    return frozenset(str(name) for name in table["a_named"])


_ROLE_FILLER = (
    r"(?:(?:wavelengths?|detection|detected|filters?|set|in|the|a|range|of|at|about|around|"
    r"near|approximately|approx\.?|ca\.?|between|to|=|:|~|≈)\s*){0,6}")
"""Words between a role and its number in prose: "excitation in the range 530-560 nm",
"emission detection at about 590 nm", "an excitation wavelength of 485 nm"."""
RANGE_GAP = lazy_re(r"\s*(?:nm)?\s*(?:[-–]|to|and)\s*$", re.I)
"""What stands between the two ends of a range of wavelengths ("530-560", "530 to 560")."""
_ROLE_BEFORE = [
    ("excitation", lazy_re(
        rf"(?:excitation|ex\.?|λ\s?ex|exc\.?)\s*{_ROLE_FILLER}$", re.I)),
    ("emission", lazy_re(
        rf"(?:emission|em\.?|λ\s?em)\s*{_ROLE_FILLER}$", re.I)),
    ("reference", lazy_re(
        r"(?:reference|ref\.?|correction|corrected|background|blank|subtract(?:ed|ing)?|minus|"
        r"differential|second(?:ary)?\s+wavelength|dual\s+wavelength\s+of\s+\d+\s*(?:nm)?\s*and)"
        r"[\w\s]{0,18}?(?:at|of|=|:|with|to)?\s*(?:\(|\s)*$", re.I)),
]
_ROLE_AFTER = lazy_re(r"^\s*(?:nm)?\s*\(?\s*(?:as\s+(?:an?\s+|the\s+|our\s+)?)?"
                     r"(?:reference|ref\b|correction|background)"
                     r"(?![^\d()]{0,25}\d)", re.I)
"""A role word right after the number ("620 nm (reference)", "630 nm as background", "680 nm as
a reference") - not
one that goes on to a number of its own ("450 nm (reference wavelength 620-650 nm)")."""
_EMISSION_AFTER = lazy_re(r"^\s*(?:nm)?\s*\(?\s*(?:emission|em\b)", re.I)
"""An emission filter named after its number: "450 nm emission", "610 nm (emission)"."""
_EXCITATION_AFTER = lazy_re(r"^\s*(?:nm)?\s*\(?\s*(?:excitation|exc?\b)", re.I)
"""An excitation named after its number: "365 nm excitation", "485 nm (ex)"."""
_BARE_REF_RE = lazy_re(r"\b(?:ref(?:erence)?|correction|corr\.?)\s*(?:at\s*|:\s*|=\s*)?"
                          r"(?P<n>\d{3})"
                          r"(?!\d|\.\d)|"  # (a sentence's full stop may follow)
                          r"(?<![\d.])(?P<m>\d{3})\s*(?:as\s+)?(?:ref(?:erence)?|corr(?:ection)?)\.?"
                          r"(?=\s*(?:[,;.)]|$)|\s+(?:on|at|in|with|and|wavelength|filter)\b)",
                       re.I)
"""A reference wavelength with no unit, its word before or after it: "ref 650", "650 ref on
the reader" (after it, the word ends the phrase: "100 reference wells" is no wavelength)."""
_EXEM_RE = lazy_re(r"(?:ex(?:citation)?\s*/\s*em(?:ission)?)\s*[:=]?\s*(?P<a>\d{3})\s*"
                      r"(?:nm)?\s*/"
                      r"\s*(?P<b>\d{3})", re.I)

_BARE_ROLE_RE = lazy_re(
    r"(?<![A-Za-z])(?P<role>excitation|emission|exc|ex|em|λ\s?ex|λ\s?em)\.?\s*"
    r"(?:wavelength\s*)?(?:at|of|=|:)?\s*(?P<n>\d{3})(?!\d|\.\d|\s*(?:[µμumn]?[lL]\b|%|[mµu]g\b|"
    r"s\b|sec|min|h\b|°|rpm|x\b|nm\s*/))", re.I)
"""A fluorescence wavelength with no unit, named by its role: "ex 560 / em 590",
"excitation 544, emission 590" (a reader's settings, always in nm)."""


def find_wavelengths(text: str) -> list[Found]:
    """Wavelengths in nm with their role: ``450 nm``, ``A410``, ``OD450``, ``450 and 590 nm``,
    ``450 nm, correction at 570 nm``, ``(620 nm correction)``, ``Ex/Em 485/535 nm``."""
    return list(_find_wavelengths(text))


@lru_cache(maxsize=4096)
def _find_wavelengths(text: str) -> tuple[Found, ...]:
    if not _WAVELENGTH_HINT.search(text):
        return ()
    hits: list[Found] = []
    for match in _EXEM_RE.finditer(text):
        for name, role in (("a", "excitation"), ("b", "emission")):
            value = float(match.group(name))
            hits.append(Found("wavelength", value, match.start(name), match.end(name),
                              match.group(name), "nm", role=role))
    for match in _BARE_ROLE_RE.finditer(text):
        value = float(match.group("n"))
        if 200 <= value <= 1000 and not any(h.start <= match.start("n") < h.end for h in hits):
            role = "emission" if match.group("role").lower().lstrip("λ ").startswith("em") \
                else "excitation"
            hits.append(Found("wavelength", value, match.start("n"), match.end("n"),
                              match.group("n"), "nm", role=role))
    seen = {(h.start, h.end) for h in hits}
    for match in _WL_LIST_RE.finditer(text):
        for number in re.finditer(_WL, match.group("list")):
            start = match.start("list") + number.start()
            end = match.start("list") + number.end()
            if any(s <= start < e for s, e in seen):
                continue
            value = float(number.group(0))
            if value >= 200:  # with its unit: "150 nm" may be a particle's size, no read
                hits.append(Found("wavelength", value, start, end, number.group(0), "nm"))
    for match in _WL_OD_RE.finditer(text):
        start, end = match.start("n"), match.end("n")
        if any(h.start <= start < h.end for h in hits):
            continue
        if match.group(0) in _cell_lines():
            continue  # "Cells: A549, plated the day before": a cell line, no read at 549 nm
        value = float(match.group("n"))
        if 200 <= value <= 1000:
            hits.append(Found("wavelength", value, start, end, match.group(0), "nm"))
    for match in _BARE_REF_RE.finditer(text):
        group = "n" if match.group("n") else "m"
        start, end = match.start(group), match.end(group)
        value = float(match.group(group))
        if 200 <= value <= 1000 and not any(h.start <= start < h.end for h in hits):
            hits.append(Found("wavelength", value, start, end, match.group(group), "nm",
                              role="reference"))
    hits.sort(key=lambda h: h.start)
    for hit in hits:
        if hit.role:
            continue
        before = text[max(0, hit.start - 40):hit.start]
        for role, regex in _ROLE_BEFORE:
            if regex.search(before):
                hit.role = role
                break
        if not hit.role and _ROLE_AFTER.match(text[hit.end:hit.end + 30]):
            hit.role = "reference"
        elif not hit.role and _EMISSION_AFTER.match(text[hit.end:hit.end + 20]):
            hit.role = "emission"
        elif not hit.role and _EXCITATION_AFTER.match(text[hit.end:hit.end + 20]):
            hit.role = "excitation"
    joined: list[Found] = []
    for hit in hits:
        first = joined[-1] if joined else None
        if first is not None and first.role in ("excitation", "emission", "reference") \
                and not hit.role \
                and not first.alternatives and RANGE_GAP.match(text, first.end, hit.start):
            # "excitation 530-560 nm", "reference 620-650 nm": one setting stated as a range;
            # the read takes its first end, and the other end is the same setting, not a
            # wavelength unused
            first.alternatives.append(hit.value)
            first.end = hit.end
            continue
        joined.append(hit)
    return tuple(joined)
