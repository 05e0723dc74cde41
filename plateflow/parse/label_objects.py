"""A plate named as a label before a verb with no object: the plate is that verb's object.

"cell plate: discard, or keep for CTG if needed" discards the plate; read with the label as
context only ("Left pipette: 100 µL ...", where the label names the tool), the bare
"discard" emptied the wells of the deck plate, after its read.  The words are in
``lexicon/plate_labels.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.lexicons import lexicon
from plateflow.parse.read_patterns import _LABEL
from plateflow.parse.verbs import clause_verb


@cache
def _patterns() -> tuple[re.Pattern[str], re.Pattern[str]]:
    """(a label ending in a plate noun, what follows a verb with no object)."""
    data = lexicon("plate_labels.yaml")
    plate = re.compile(rf"\b(?:{trie_alternation(data['plate_nouns'])})\s*$", re.I)
    no_object = re.compile(
        rf"\s*(?:[,;.)]|$|(?:{trie_alternation(data['no_object'])})\b)", re.I)
    return plate, no_object


def plate_label_as_object(clause: str) -> str | None:
    """ "cell plate: discard, or keep ..." as "discard the cell plate, or keep ...", when
    the label before the colon names a plate and the verb after it takes no object; None
    otherwise."""
    label = _LABEL.match(clause) if ":" in clause else None
    if label is None:
        return None
    name = label.group("label").strip()
    plate, no_object = _patterns()
    if not plate.search(name):
        return None
    rest = clause[label.end():]
    hit = clause_verb(rest)
    if hit is None or hit.form != "imperative" or hit.start > 0 or \
            not no_object.match(rest, hit.end):
        return None
    article = "" if re.match(r"(?:the|this|that|each|all|every)\b", name, re.I) else "the "
    return f"{rest[:hit.end]} {article}{name}{rest[hit.end:]}"
