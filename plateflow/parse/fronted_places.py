"""A destination fronted before a line's liquid: "Into columns 3-24, 10 uL of X was
dispensed first", "Into E2-G2 (max release), 10 uL 10X lysis buffer, 37 C, 45 min".

A passive's subject, or the words before a verbless line's volume, are read as the liquid;
with the destination and its comma there the name was not found, the step's liquid was
"unnamed" and the run filled it with a liquid named elsewhere (a methods paragraph's
compound addition became the substrate of a later sentence).  The destination stays in the
clause, where the wells are read.  The words are in ``lexicon/fronted_places.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lexicons import lexicon
from plateflow.parse.verbs import clause_verb

_WELL_RANGE = r"[A-P]\d{1,2}\s*(?:(?:-|–|to|through)\s*[A-P]\d{1,2})?"


@cache
def _fronted_place() -> re.Pattern[str]:
    """The place and its comma: "Into columns 3-24, ", "To all assay wells, ", "In A1-H2, ",
    "Into E2-G2 (max release), " (a bracketed remark may follow the place)."""
    data = lexicon("fronted_places.yaml")
    openers = trie_alternation(data["place_openers"])
    quantifiers = trie_alternation(data["place_quantifiers"])
    nouns = trie_alternation(data["place_nouns"])
    return re.compile(
        rf"^\s*(?:{openers})\s+(?P<place>(?:(?:{quantifiers})\s+)?"
        rf"(?:[^,;()]{{0,60}}?\b(?:{nouns})\b\.?[^,;()]{{0,40}}?|{_WELL_RANGE})"
        r")\s*(?:\([^()]{0,60}\)\s*)?,\s*(?=\S)", re.I)


def _place(text: str) -> re.Match[str] | None:
    """The fronted place of ``text`` and its comma, or None; a purpose ("To keep the wells
    moist, ...") opens with a verb and is no place."""
    found = _fronted_place().match(text)
    if found is None:
        return None
    verb = clause_verb(found.group("place"))
    return None if verb is not None and verb.form == "imperative" and verb.start == 0 else found


def without_fronted_place(subject: str) -> str:
    """A passive's ``subject`` without the destination fronted before it ("Into columns
    3-24, 10 uL of X" -> "10 uL of X"), or ``subject`` itself when none is."""
    found = _place(subject)
    return subject[found.end():] if found else subject


def fronts_a_place(clause: str) -> bool:
    """Whether ``clause`` opens with a destination and its comma ("To the blank wells, 100 uL
    PBS"): a place, not a purpose or a condition ("To ...", "In ...")."""
    return _place(clause) is not None


def is_fronted_place(before: str) -> bool:
    """Whether the words before a verbless line's volume are only its destination ("Into
    E2-G2 (max release),", "In columns 3-4,"): no liquid is named there."""
    found = _place(f"{before.rstrip(' ,')}, x")
    return found is not None and found.end() == len(before.rstrip(" ,")) + 2


@cache
def _condition() -> re.Pattern[str]:
    words = trie_alternation(lexicon("fronted_places.yaml")["fronted_conditions"], gap=r"\s+")
    return re.compile(rf"^\s*(?:then\s+)?(?:{words})\s*[,:;]?\s*$", re.I)


def is_fronted_condition(before: str) -> bool:
    """Whether the words before a verbless line's volume are only a condition ("In the dark,",
    "On ice,", "At 37 °C,"): no liquid is named there; the condition holds for the line's wait."""
    from plateflow.parse.quantities import find_temperatures

    if _condition().match(before):
        return True
    text = before.strip(" ,:;")
    temps = find_temperatures(text)
    return len(temps) == 1 and not re.sub(r"^(?:at|@)\s*", "", text[:temps[0].start].strip(),
                                          flags=re.I) and temps[0].end >= len(text)
