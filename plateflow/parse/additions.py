"""A buffer added to the wells of layout roles is an addition, not those wells' own liquid.

"Add 10 µL of matrix solution to the background, standard and control wells", "Add 25 µL
of assay buffer to the blank and sample wells", "pipette 50 µL diluent into the standard
wells": the buffer goes into those wells from a reservoir, on top of (or before) their own
standard, sample or control.  Only a buffer sent to the blank wells alone is the blanks'
own liquid ("100 µL assay buffer to the blank wells" is the blank).

:func:`addition_target` gives such a dispense its target (one role, or a selection of
several) so that it stays a reservoir liquid with the right wells, named as the text names
it.  The buffer words are ``buffer_like`` in ``lexicon/additions.yaml``; the role words are
the ``roles`` of ``lexicon/groups.yaml`` plus its ``blank_words`` ("background").
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.selection import WellSelection
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_PAREN = lazy_re(r"\([^()]*\)")
_SAMPLE_LIKE = lazy_re(r"\b(?:standards?|samples?|calibra\w*|controls?|specimens?|"
                          r"unknowns?|blanks?|qcs?)\b", re.I)


@cache
def _words() -> tuple[re.Pattern[str], dict[str, str]]:
    words = lexicon("additions.yaml")
    groups = lexicon("groups.yaml")
    buffer_like = re_compile(r"\b(?:" + "|".join(
        re.escape(str(w)).replace(r"\ ", r"\s+") for w in words["buffer_like"]) + r")\b", re.I)
    roles = {str(w).lower(): role for role, ws in groups["roles"].items() for w in ws}
    roles.update({str(w).lower(): "blanks" for w in words["blank_words"]})
    return buffer_like, roles


def is_blank_qualifier(words: str) -> bool:
    """True when the words before a role word make it a blank ("background control",
    "zero standard", "reagent blank"): its liquid is the buffer it gets."""
    _, roles = _words()
    low = words.lower()
    return roles.get(low) == "blanks" or any(roles.get(w) == "blanks" for w in low.split())


_LIST = lazy_re(r"(?P<list>(?:[\w-]+(?:\s*,\s*(?:and\s+|or\s+)?|\s+and\s+|\s+or\s+|\s*&\s*|"
                   r"\s+))*?[\w-]+)\s+wells?\b", re.I)


def addition_target(reagent: str, destination: str, clause: str = ""
                    ) -> str | WellSelection | None:
    """The role wells a buffer-like liquid is added to, when that is not the blanks alone.

    One role gives that role's target ("standards"), several a selection of them; None
    when the liquid is not buffer-like, names a sample-like word, or the destination
    names no role wells (the other rules decide).  The blanks alone count too when
    ``clause`` says the liquid comes on top of what they hold ("Blank well add additional
    30 uL buffer": ``top_up`` of ``lexicon/additions.yaml``).
    """
    buffer_like, _ = _words()
    if not reagent or not buffer_like.search(reagent) or _SAMPLE_LIKE.search(reagent):
        return None
    found = _named_roles(destination)
    if found is None or (found[0] == ["blanks"] and not _top_up().search(clause)):
        return None
    return _target(found[0], found[1])


@cache
def _top_up() -> re.Pattern[str]:
    words = "|".join(re.escape(str(w)) for w in lexicon("additions.yaml")["top_up"])
    return re.compile(rf"\b(?:{words})\b", re.I)


def without_top_up(name: str) -> str:
    """``name`` without a leading top-up word ("additional buffer working liquid" is the
    buffer working liquid, one reservoir with the first addition's)."""
    match = _top_up().match(name)
    return name[match.end():].lstrip() or name if match else name


def role_addition(reagent: str, destination: str) -> str | WellSelection | None:
    """The role wells any reservoir liquid goes to when the text names only those.

    "Add 50 µL of conjugate to the standard and sample wells", "stop solution into the
    control wells", "substrate to the blank wells only": those wells, not the whole plate
    (which would put conjugate into the blanks).  None when the liquid names a layout
    liquid, when the destination is every well ("to each well, including the blank
    wells") or when it names no role wells.
    """
    if not reagent or _SAMPLE_LIKE.search(reagent) or EVERY_WELL.search(destination):
        return None
    where = _AS_WELL_AS.sub(_same_length_and, _PAREN.sub(" ", destination))
    found = _named_roles(where, strict=True)
    if found is None:
        return None
    roles, phrase, end = found
    rest = where[end:]
    while (more := _named_roles(rest, strict=True)) is not None:
        # "to the sample and standard wells, and to the blank wells": every list counts
        roles += [r for r in more[0] if r not in roles]
        phrase = f"{phrase} and {_LEAD_JOINT.sub('', more[1])}"
        rest = rest[more[2]:]
    if _WELLS_WORD.search(rest):
        return None  # a later "... wells" that names no role: more than roles
    return _target(roles, phrase)


_WELLS_WORD = lazy_re(r"\bwells?\b", re.I)
_AS_WELL_AS = lazy_re(r"\bas\s+well\s+as\b", re.I)


def _same_length_and(match: re.Match[str]) -> str:
    """"as well as" read as "and", padded so that positions in the text stay put."""
    return "and".ljust(len(match.group(0)))
_LEAD_JOINT = lazy_re(r"^(?:and|or|then)\s+", re.I)


EVERY_WELL = lazy_re(r"\b(?:all|every|each)\s+(?:of\s+the\s+)?(?:used\s+|other\s+|remaining\s+|"
                      r"plate\s+)?wells?\b", re.I)
"""A destination that is the whole plate, whatever role wells it also mentions."""


def _named_roles(destination: str, strict: bool = False
                 ) -> tuple[list[str], str, int] | None:
    """The roles of "the standard, sample and control wells", the phrase and where it ends
    (in ``destination`` with its brackets blanked), or None when
    the list names no role.  ``strict``: None as soon as one listed part is not a role
    ("all experimental samples and to the wells of the dilution series" names more than
    the samples); otherwise the list ends at the first part that is not one."""
    _, roles = _words()
    where = _PAREN.sub(" ", destination)
    match = _LIST.search(where)
    if match is None:
        return None
    found: list[str] = []
    for part in re.split(r"\s*,\s*(?:and\s+|or\s+)?|\s+and\s+|\s+or\s+|\s*&\s*",
                         match.group("list")):
        word = re.sub(r"^(?:(?:to|into|in|the|each|all|of|appropriate|respective)\s+)+", "",
                      part.strip().lower())
        role = roles.get(word) or (roles.get(word[:-1]) if word.endswith("s") else None)
        if role is None and " " in word:  # "maximum-release control": a group of a role
            qualifier, last = word.rsplit(" ", 1)
            role = roles.get(last) or (roles.get(last[:-1]) if last.endswith("s") else None)
            if role is not None and is_blank_qualifier(qualifier):
                role = "blanks"  # "the background control wells": a blank, buffer and all
        if role is None:
            if found and not strict:
                break
            return None
        if role not in found:
            found.append(role)
    return (found, " ".join(match.group(0).split()), match.end()) if found else None


def _target(found: list[str], phrase: str) -> str | WellSelection:
    return found[0] if len(found) == 1 else WellSelection(include=found, phrase=phrase)
