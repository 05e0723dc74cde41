"""A purpose or a frame said before a verbless addition: "To keep the outer wells moist, 200 uL
PBS in each outer well", "For background, 100 µL buffer in H11 and H12".

The purpose's verb ("keep", "prevent") was read as the sentence's step, so the addition was
lost (with a warning) or, after "For ...", dropped without one.  :func:`fronted_purpose_last`
writes such a sentence with its purpose after the addition, in brackets, as a remark: "200 uL
PBS in each outer well (to keep the outer wells moist)".  Only a sentence whose rest opens
with a volume and says no verb; "To each well, add ..." (a place), "To stop the reaction, add
..." (a main verb follows) and "For the colour I use pNPP, 100 µl a well" (a clause) are left
as they are.
"""

from __future__ import annotations

import re

from plateflow.parse.fronted_places import fronts_a_place, is_fronted_condition
from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_durations, find_volumes
from plateflow.parse.verbs import clause_verb

_FRONTED = lazy_re(
    r"^(?P<lead>\s*)(?P<word>to|for)\s+(?P<what>[^,;:()]{3,80}?)\s*,\s*(?P<rest>\S.*)$",
    re.I | re.S)
_NO_VERB = lazy_re(r"(?:the|a|an|all|each|every|both|these|those|this|that|its|their|wells?|"
                   r"rows?|columns?|[A-P]\d)\b", re.I)
"""What follows "to" in a place, not in a purpose ("to the blank wells", "to A1-A3")."""
_SUBJECT = lazy_re(r"\b(?:i|we|you|they|he|she|one)\s+[a-z]", re.I)
"""A subject and its verb: the words hold a clause ("the colour I use pNPP")."""


def fronted_purpose_last(sentence: str) -> str:
    """``sentence`` with a fronted purpose moved after the addition it frames (see module)."""
    if "," not in sentence or not re.match(r"\s*(?:to|for)\s", sentence, re.I):
        return sentence
    found = _FRONTED.match(sentence)
    if found is None:
        return sentence
    rest, what, word = found.group("rest"), found.group("what"), found.group("word")
    volumes = find_volumes(rest)
    if not volumes or volumes[0].start != 0 or clause_verb(rest) is not None:
        return sentence  # "..., 50 uL X was mixed with ...": the rest says its verb
    if word.lower() == "for" and (clause_verb(what) is not None or _SUBJECT.search(what)):
        return sentence  # "For the colour I use pNPP, 100 µl a well": a clause, no frame
    if word.lower() == "to" and (fronts_a_place(sentence) or _NO_VERB.match(what)):
        return sentence  # "To each well, 100 µL X": a place (fronted_places)
    if word.lower() == "for" and (find_volumes(what) or find_durations(what) or
                                  re.match(r"\d", what)):
        return sentence  # "For 2 more washes, ...": the frame counts or times something
    return _with_tail(found.group("lead"), rest, f" ({word.lower()} {what.strip()})")


_CONDITION = lazy_re(r"^(?P<lead>\s*)(?P<what>[^,;:()]{2,40}?)\s*,\s*(?P<rest>\S.*)$", re.S)


def fronted_condition_last(sentence: str) -> str:
    """``sentence`` with a fronted condition after the clauses it holds for: "At 37 °C, seal
    the plate and incubate 30 min." -> "Seal the plate and incubate 30 min, at 37 °C." (the
    first clause alone had kept it, and the wait ran at room temperature).  Only a condition
    of ``fronted_places.is_fronted_condition`` before a clause with its own verb moves."""
    found = _CONDITION.match(sentence) if "," in sentence else None
    if found is None or not is_fronted_condition(found.group("what")):
        return sentence
    rest = found.group("rest")
    verb = clause_verb(rest)
    if verb is None or verb.start > 0 or verb.form == "passive":
        return sentence  # "In the dark, 100 uL TMB per well": a verbless line reads it
    what = found.group("what").strip()
    rest = rest[:1].upper() + rest[1:]
    return _with_tail(found.group("lead"), rest, f", {what[:1].lower()}{what[1:]}")


def _with_tail(lead: str, body: str, tail: str) -> str:
    """``body`` with ``tail`` before its closing full stop (or at its end)."""
    body = body.rstrip()
    end = body[-1] if body[-1] in ".;!" else ""
    return f"{lead}{body[:-1].rstrip() if end else body}{tail}{end}"
