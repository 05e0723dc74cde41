"""A sentence's colon, read before its clauses: a list of liquids after a dispense ("Load 10 µL
per well: water in the blank wells, standards in the standard wells") and a preface before an
instruction ("We usually set this up in a clear plate at RT: put 5 µL ...").

Moved out of :mod:`.clauses` (as it was), which splits a sentence where a new verb starts.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.quantities import find_volumes
from plateflow.parse.verbs import ACTIONS, MANUAL_VERBS, clause_verb

_COLON_LIST = lazy_re(r"^(?P<head>[^:]{4,120}?)\s*:\s+(?P<items>[^:]+)$")
_LIST_ITEM = lazy_re(
    r"^\s*(?:and\s+)?(?P<liquid>[^,;]+?)\s+(?:in|into|to)\s+(?P<dest>(?:the\s+|all\s+|each\s+)?"
    r"[^,;]*?wells?\b[^,;]*)$", re.I)


def colon_list(text: str) -> list[str] | None:
    """ "Load 10 µL per well: water in the blank wells, standards in the standard wells,
    samples in the sample wells" as one dispense sentence per listed liquid."""
    match = _COLON_LIST.match(text) if ":" in text else None  # (its colon: the cheap test)
    if not match:
        return None
    head = match.group("head")
    hit = clause_verb(head)
    volumes = find_volumes(head)
    if hit is None or ACTIONS.get(hit.lemma) != "dispense" or not volumes:
        return None
    items = [i for i in re.split(r"\s*[,;]\s*|\s+and\s+(?=[^,;]+\s(?:in|into|to)\s)",
                                 match.group("items").rstrip(". ")) if i.strip()]
    pieces = []
    for item in items:
        parsed = _LIST_ITEM.match(item)
        if not parsed:
            return None
        pieces.append(f"{head[hit.start:hit.end]} {volumes[0].text} of "
                      f"{parsed.group('liquid').strip()} to {parsed.group('dest').strip()}.")
    return pieces if len(pieces) >= 2 else None


_FRONTED_CONTEXT = lazy_re(r"^(?P<head>[^:;]{8,200}?)\s*:\s+(?P<tail>\S.*)$", re.S)


def fronted_context(text: str) -> tuple[str, str] | None:
    """ "We usually set this up in a clear plate at room temperature: put 5 µL ... ":
    (context, instruction) when a clause that gives no instruction of its own (no
    imperative verb, no volume) stands before a colon and an imperative plate action
    follows it; None otherwise.  The instruction is read as a step, never the whole
    sentence as a note because of its preface."""
    match = _FRONTED_CONTEXT.match(text) if ":" in text else None  # (the colon test first)
    if not match:
        return None
    head, tail = match.group("head"), match.group("tail")
    if find_volumes(head):
        return None  # "Load 10 µL per well: ..." is an instruction with its list
    said = clause_verb(head)
    if said is not None and said.form == "imperative":
        return None  # "Prepare the wash buffer: dilute ..." is an instruction of its own
    hit = clause_verb(tail)
    if hit is None or hit.form != "imperative" or hit.start > 12 \
            or ACTIONS.get(hit.lemma) is None or hit.lemma in MANUAL_VERBS:
        return None
    return head, tail
