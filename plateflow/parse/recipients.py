"""Wells as the subject of an addition: "the NSB wells get 25 µL assay diluent", "blank wells
receive 100 µL of buffer", "columns 11-12 are given 50 µL diluent" say the same as "Add 25 µL
assay diluent to the NSB wells": the wells receive, the liquid is the object.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_volumes
from plateflow.parse.verbs import ADVERBS
from plateflow.parse.volume_subjects import volume_subject_first
from plateflow.parse.wells import explicit_wells

_RECIPIENT = lazy_re(
    r"^(?:the\s+)?(?P<group>(?:[\w/+-]+\s+){0,3}?(?:wells?|rows?\s+\w+(?:\s*[-–]\s*\w+)?|"
    r"columns?\s+\d+(?:\s*[-–,]\s*\d+)*))\s+"
    # an adverb before the verb: "the outer wells just get 100 µL PBS", "blanks then receive"
    rf"(?:(?:{'|'.join(sorted(a for a in ADVERBS if a.isalpha()))}|only|instead)\s+)?"
    r"(?:get|gets|got|receive|receives|received|(?:are|is|were|was)\s+given|take|takes)\s+"
    r"(?P<what>(?:\d[\d.,]*|an?\s+)\s*[^;]*?)\s*(?P<end>[.;]?)\s*$", re.I)
"""The receiving wells, the verb of receiving, and what they get (a quantity first)."""


_ADVERB = rf"(?:(?:{'|'.join(sorted(a for a in ADVERBS if a.isalpha()))}|only|instead)\s+)?"


@cache
def _role_recipient() -> re.Pattern[str]:
    """A layout role as the subject ("the standards then received 50 µL of X"): its wells
    receive (the role words of ``lexicon/groups.yaml``)."""
    words = sorted({w for names in lexicon("groups.yaml")["roles"].values() for w in names
                    if " " not in w}, key=lambda w: (-len(w), w))  # (a set: fix the order)
    return re.compile(
        rf"^(?:the\s+|all\s+)?(?P<role>{'|'.join(map(re.escape, words))})\s+{_ADVERB}"
        r"(?:received|receive|got|get|were\s+given|are\s+given)\s+"
        r"(?P<what>\d[\d.,]*\s*[^;]*?)\s*(?P<end>[.;]?)\s*$", re.I)


def _role_first(text: str) -> str | None:
    """"The standards then received 50 µL of X" as "Add 50 µL of X to the standard wells", or
    None: a role's wells are its subject."""
    match = _role_recipient().match(text.strip())
    if match is None or not find_volumes(match.group("what")):
        return None
    role = match.group("role").lower()
    singular = next(names[0] for names in lexicon("groups.yaml")["roles"].values()
                    if role in names)
    return f"Add {match.group('what')} to the {singular} wells{match.group('end') or '.'}"


_COMMA = lazy_re(r",\s+")
_RESUMED = lazy_re(
    rf"^(?:those|these|they)\s+(?:(?:{'|'.join(sorted(a for a in ADVERBS if a.isalpha()))}|only|"
    r"instead)\s+)?(?:get|got|receive|received|(?:are|were)\s+given|take)\s+(?P<what>(?:\d[\d.,]*|an?\s+)[^;]*?)"
    r"\s*[.;]?\s*$", re.I)
"""A clause whose subject is a pronoun for the wells named before it: "those get 50 µL X"."""
_DETERMINED = lazy_re(r"(?:each|every|all|both|these|those)\s", re.I)
_NO_LIQUID = lazy_re(r"\s*(?:more|less|extra|again)\b", re.I)
_VERBS = (" get", " got", " receive", " given", " take")


def _outside_brackets(text: str) -> list[str]:
    """``text`` cut at each semicolon that no bracket encloses."""
    pieces, depth, start = [], 0, 0
    for index, char in enumerate(text):
        if char in "([":
            depth += 1
        elif char in ")]":
            depth = max(0, depth - 1)
        elif char == ";" and depth == 0:
            pieces.append(text[start:index])
            start = index + 1
    return [*pieces, text[start:]]


def recipient_first(text: str) -> str:
    """``text`` as "Add <what> to the <wells>." when wells are its subject (else unchanged);
    a volume as the subject is put in the readers' order too (:mod:`.volume_subjects`)."""
    text = volume_subject_first(text)
    for verb in _VERBS:  # (the verbs first: rarer than the well words; a loop of "in" is
        if verb in text:  # cheaper than any(map(...)))
            break
    else:
        return text
    lower = text.lower()
    if ";" not in text and (role := _role_first(text)) is not None:
        return role
    if "well" not in lower and "row" not in lower and "column" not in lower and \
            ", th" not in lower:  # (", those get": wells said by their names before)
        return text
    if ";" in text:  # "25 µL samples into wells; NSB wells get 25 µL diluent": per clause
        pieces = _outside_brackets(text)  # ("X (1 µM; the vehicle wells get DMSO)": one)
        if len(pieces) > 1:
            return "; ".join(recipient_first(piece.strip()) for piece in pieces)
    match = _RECIPIENT.match(text.strip())
    if match is None:
        # "Put 100 µL of cells in each well, the outer wells get 100 µL of PBS": a run-on
        # sentence whose later clause has the wells for its subject is two additions
        for comma in _COMMA.finditer(text):
            rest = text[comma.end():]
            before = text[:comma.start()]
            if _RECIPIENT.match(rest) and find_volumes(before):
                changed = recipient_first(rest)
                if changed != rest:
                    return f"{before}; {changed}"
            # "B11 to G11, those get 100 µL of medium": the wells said first, then a pronoun
            resumed = _RESUMED.match(rest)
            wells = explicit_wells(before) if resumed else []
            if resumed and wells and find_volumes(resumed.group("what")):
                added = f"Add {resumed.group('what')} to wells {', '.join(wells)}."
                return f"{before}; {added}" if find_volumes(before) else added
        return text
    volumes = find_volumes(match.group("what"))
    if not volumes or _NO_LIQUID.match(match.group("what")[volumes[0].end:]):
        # ("each well gets 2 h at RT", "rows A-H get 3 washes": no liquid given; "the wells
        # then get 50 µL more": of what, the text does not say)
        return text
    group = match.group("group")
    # "each well received ...": the group has its own determiner ("to each well", not "to the
    # each well")
    the = "" if _DETERMINED.match(group) else "the "
    return f"Add {match.group('what')} to {the}{group}{match.group('end') or '.'}"
