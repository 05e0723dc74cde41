"""Methods sentences whose subject is a measured volume, with the place fronted or the other
liquids "mixed with" it.

"In a black 96-well plate, 80 µL of supernatant was mixed with 10 µL of cofactor and 10 µL of
reductase" and "In each well, 50 µL of sample was added" put the place first: the reader took
the place for the clause and named no liquid, and "mixed with" read as bench mixing.  In the
plate each measured volume is an addition of its own, in the order written.
:func:`volume_subject_first` writes such a sentence in the order the readers know: "80 µL of
supernatant was added in a black 96-well plate, followed by 10 µL of cofactor and 10 µL of
reductase".  A sentence that names no well or plate is left alone ("50 µL of X was mixed with
950 µL of buffer" makes a dilution in a tube).
"""

from __future__ import annotations

import re

from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import NUMBER

_VOLUME = rf"{NUMBER}\s*(?:µ|μ|u|m)[lL]\b"
_PLACE = (r"(?:in|into)\s+(?:a|an|the|each|every|all)\b[^,;]{0,60}?\b"
          r"(?:wells?|(?:micro)?plates?)")
_SENTENCE = lazy_re(
    rf"^\s*(?:(?P<place>{_PLACE})\s*,\s*)?(?P<subject>{_VOLUME}[^;]*?)\s+"
    r"(?P<aux>was|were|is|are)\s+(?:then\s+|first\s+)?"
    r"(?P<verb>added|dispensed|pipetted|placed|loaded|mixed|combined)\b(?P<tail>.*)$",
    re.I | re.S)
_VOLUMES = lazy_re(_VOLUME, re.I)
_WITH_VOLUME = lazy_re(rf"^\s+with\s+(?={_VOLUME})", re.I)
_AUX = gated(r"\s(?:was|were|is|are)\s", ("was", "were", "is", "are"), re.I)
_PLATE_WORD = lazy_re(r"\b(?:wells?|(?:micro)?plates?)\b", re.I)


def where_of(place: str | None) -> str:
    """The fronted place as it follows the verb ("" when none was fronted)."""
    return f" {place}" if place else ""


def volume_subject_first(text: str) -> str:
    """``text`` as "<volume of X> was added <place>, followed by <the liquids mixed with it>"
    (or with its fronted place after the verb); a list of measured liquids "combined" or "mixed"
in the wells as "Add <the list> <place>"; any other text as it is."""
    if not _AUX.search(text) or not _PLATE_WORD.search(text):
        return text  # (most sentences: no passive, or no plate word)
    match = _SENTENCE.match(text)
    if match is None:
        return text
    place, tail = match.group("place"), match.group("tail")
    verb = match.group("verb").lower()
    mixed = verb in {"mixed", "combined"}
    with_volume = _WITH_VOLUME.match(tail) if mixed else None
    if mixed and with_volume is None:
        if len(_VOLUMES.findall(match.group("subject"))) < 2:
            return text  # "X was mixed gently": no liquids named with it
        # "In each well, 140 µL of A, 20 µL of B and 20 µL of C were combined": the measured
        # liquids are put into the well one after another, in the order written
        # (said as the instruction, the readers' form that carries one place to every liquid)
        return f"Add {match.group('subject')}{where_of(place)}{tail}"
    if not place and not mixed:
        return text  # "50 µL of X was added to each well": the readers' own order
    where = where_of(place)
    if with_volume is not None:
        return (f"{match.group('subject')} {match.group('aux')} added{where}, followed by "
                f"{tail[with_volume.end():]}")
    return f"{match.group('subject')} {match.group('aux')} {match.group('verb')}{where}{tail}"
