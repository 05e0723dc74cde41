"""Languages that may open a clause with its object: a Polish recipe writes "Płytkę przemyć
3 razy" (the plate wash 3 times) as often as "Przemyć płytkę 3 razy".

The reader's grammar looks for the verb first, and "plate wash 3 times" reads as a name.
:func:`verb_before_object` puts such a fronted object (a phrase of the language's
``fronted_objects`` table: the plate, the wells, the absorbance) after the verb that follows it
(a form of the table's ``verbs``), before the sentence is rewritten word by word: "Płytkę
przemyć 3 razy" -> "przemyć płytkę 3 razy" -> "wash plate 3 times".  Only where the object opens
its clause: at the sentence's start (after a list mark), after a comma or semicolon, or after a
word of the table's ``openers`` ("i", "następnie").
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk


def _alternation(phrases: Iterable[str]) -> str:
    """The phrases as one alternation, longest first, their words apart by any space."""
    return "|".join(r"\s+".join(map(re.escape, p.split()))
                    for p in sorted(set(phrases), key=len, reverse=True))


def object_first_pattern(objects: Iterable[str], verbs: Iterable[str],
                         openers: Iterable[str]) -> re.Pattern[str] | None:
    """The pattern of a fronted object and its verb at a clause's start, or None when the
    table names no ``objects``."""
    objects, verbs = list(objects), list(verbs)
    if not objects or not verbs:
        return None
    joins = _alternation(openers)
    after_join = rf"|(?<![\w-])(?:{joins})\s+" if joins else ""
    return re_compile(
        rf"(?:^[\s\d.)*•-]*|(?<=[,;:])\s+{after_join})"
        rf"(?P<object>(?<![\w-])(?:{_alternation(objects)}))(?P<gap>\s+)"
        rf"(?P<verb>(?:{_alternation(verbs)}))(?![\w-])", re.I)


def verb_before_object(sentence: str, pattern: re.Pattern[str] | None) -> str:
    """``sentence`` with each clause's fronted object put after its verb ("Płytkę przemyć
    3 razy" -> "Przemyć płytkę 3 razy"); unchanged where ``pattern`` is None or finds none."""
    if pattern is None:
        return sentence

    def swap(match: re.Match[str]) -> str:
        obj, verb = match.group("object"), match.group("verb")
        if obj[:1].isupper():  # the sentence's capital goes with the word that now opens it
            verb, obj = verb[:1].upper() + verb[1:], obj[:1].lower() + obj[1:]
        lead = match.group(0)[:match.start("object") - match.start()]
        return f"{lead}{verb}{match.group('gap')}{obj}"

    return pattern.sub(swap, sentence)
