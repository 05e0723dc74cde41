"""Clause fragments that are no part of a step's liquid or that change its verb.

"blocking buffer with a multipipetter" (the tool), "or quadruplicate" (a replicate note),
"rinse and wash the plate" (two verbs of one action), "from column 1 of the reservoir"
(a transfer that is a dispense).
"""

from __future__ import annotations

import re

from plateflow.parse.labware import is_labware
from plateflow.parse.lazy import lazy_re
from plateflow.parse.verbs import ACTIONS, lemma

_TOOL_TAIL = lazy_re(r"^(?P<head>.*?)\s*\b(?:with|using|by)\s+(?P<tool>[^,;]{1,60})$", re.I)
_REPLICATES = lazy_re(r"^(?:(?:or|and|in)\s+)*(?:duplicates?|triplicates?|quadruplicates?|"
                         r"replicates?|singlicates?|parallel)\b", re.I)


def without_tool(reagent: str) -> str:
    """A reagent phrase without the tool that dispenses it or a replicate fragment:
    "blocking buffer with a multipipetter" -> "blocking buffer"; "or quadruplicate" -> ""."""
    if _REPLICATES.match(reagent):
        return ""
    tail = _TOOL_TAIL.match(reagent)
    if tail and is_labware(tail.group("tool")):
        return tail.group("head").strip(" ,")
    return reagent


FROM_SOURCE = lazy_re(r"\bfrom\b(.{0,120}?)(?:\bto\b|\binto\b|\bonto\b|$)", re.I)
OFF_PLATE_SOURCE = lazy_re(r"\b(?:reservoirs?|troughs?|tubes?|tube\s*racks?|racks?|bottles?|"
                               r"vials?|falcons?|eppendorfs?|stock)\b", re.I)
"""Where a transfer draws from when it is a dispense: labware off the assay plate."""
_HOLDER_WORDS = lazy_re(
    r"^(?:(?:the|a|an|each|every|all|both|its|their|fresh|[\d]+|eight|four|twelve)\s+)+|"
    r"\s*\b(?:reservoirs?|troughs?|tubes?|tube\s*racks?|racks?|bottles?|vials?|falcons?|"
    r"eppendorfs?|strip)\b.*$", re.I)
_POSITION = lazy_re(r"\b(?:columns?|rows?|slots?|positions?|wells?|[A-P]\d{1,2}|P\d+|matching|"
                    r"corresponding|respective|appropriate|same|correct|designated|assigned|"
                    r"source|own|first|second|next|last|other)\b", re.I)
"""A source named by its place or its match to the well ("the matching reservoir position"),
not by what it holds."""


def held_liquid(source: str) -> str:
    """The liquid an off-plate source is named for ("the 8 culture tubes" -> "culture", "the
    lysate tubes" -> "lysate"), or "" where it names a place only ("column 1 of the
    reservoir", "the tubes in rack 2")."""
    name = _HOLDER_WORDS.sub("", source.strip()).strip(" ,.")
    if len(name) < 2 or _POSITION.search(name) or not re.search(r"[A-Za-z]{2}", name):
        return ""
    return name
_VERB_PAIR = lazy_re(r"^(\s*)([A-Za-z]+)\s+(?:and|or|&|/)\s+([A-Za-z]+)\b")


def one_action(text: str) -> str:
    """"Rinse and wash the plate 5 times", "Cover or seal the plate": two verbs of one
    action sharing their object are that action once, not two steps."""
    pair = _VERB_PAIR.match(text)
    if pair:
        first, second = lemma(pair.group(2)), lemma(pair.group(3))
        if first and second and first != second and ACTIONS.get(first) and \
                ACTIONS.get(first) == ACTIONS.get(second):
            return f"{pair.group(1)}{pair.group(3)}{text[pair.end():]}"
    return text
