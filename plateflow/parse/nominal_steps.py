"""Steps written as action nouns: "Removal of the medium from the wells" is "Remove the medium
from the wells"; "put the plate on the block for addition of the inhibitor" ends in an addition.

Robot reports and methods sections often name each step by its noun ("Dilution of the
stock ...", "Addition of 50 µL ..."). :func:`verbal_step` rewrites a sentence that starts
with such a noun and ``of`` to the noun's verb, so the usual builders read it and the usual
rules decide plate work or preparation; :func:`purpose_step` turns a trailing purpose
("... for the addition of X") into a clause of its own.  The words are in
``lexicon/nominal_steps.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.gate import Gated, gated, phrase_needles
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon


@cache
def _lexicon() -> tuple[re.Pattern[str], dict[str, str], Gated, dict[str, str]]:
    data = lexicon("nominal_steps.yaml")
    nouns = {k.lower(): v for k, v in data["nouns"].items()}
    purposes = {k.lower(): v for k, v in data["purpose_nouns"].items()}
    noun_words = trie_alternation(nouns, gap=None)
    purpose_words = trie_alternation(purposes, gap=None)
    lead = re_compile(
        rf"^(?P<lead>\s*(?:(?:then|next|finally|subsequently|afterwards|first)\s*,?\s+)?)"
        rf"(?:the\s+)?(?P<noun>{noun_words})\s+of\s+(?=\S)", re.I)
    purpose = gated(
        rf"\s*,?\s+(?:for|before)\s+(?:the\s+)?(?P<noun>{purpose_words})\s+of\s+"
        rf"(?P<what>[^.;]{{2,160}}?)\s*(?P<end>[.;]?\s*)$", phrase_needles(list(purposes)), re.I)
    return lead, nouns, purpose, purposes


@cache
def _nominal_washes() -> tuple[re.Pattern[str], re.Pattern[str]]:
    data = lexicon("nominal_steps.yaml")
    nouns = trie_alternation(map(str, data["wash_nouns"]))
    counts = trie_alternation(map(str, data["count_nouns"]))
    count = rf"(?P<n>\d{{1,2}})\s*(?:{counts})\b"
    noun_first = re_compile(
        rf"^(?P<lead>\s*)(?:the\s+)?(?:{nouns})\s*[:,]\s*{count}\s*(?:,\s*)?", re.I)
    count_first = re_compile(rf"^(?P<lead>\s*){count}\s+of\s+(?:{nouns})\b\s*", re.I)
    return noun_first, count_first


def nominal_wash(text: str) -> str:
    """"plate wash, 4 cycles with PBS-T" / "4 cycles of plate washing with X" -> "Wash 4 times
    with ..." (else unchanged): the wash noun and its count, with no verb."""
    if "ash" not in text and "ins" not in text:
        return text
    for pattern in _nominal_washes():
        match = pattern.match(text)
        if match:
            return f"{match.group('lead')}Wash {match.group('n')} times {text[match.end():]}"
    return text


def verbal_step(text: str) -> str:
    """``text`` with a leading "<action noun> of ..." rewritten to the verb (else unchanged)."""
    lead, nouns, _, _ = _lexicon()
    match = lead.match(text)
    if match is None:
        return text
    verb = nouns[match.group("noun").lower()]
    return f"{match.group('lead')}{verb.capitalize()} {text[match.end():]}"


def purpose_step(text: str) -> str:
    """ "Put the plate back on the deck for addition of X" -> "..., then add X" (else unchanged).

    Only a sentence whose own verb does not already name that step: "Add X for the addition
    of Y" is left alone.
    """
    _, _, purpose, purposes = _lexicon()
    match = purpose.search(text)
    if match is None:
        return text
    verb = purposes[match.group("noun").lower()]
    head = text[:match.start()]
    if re.match(rf"\s*(?:\w+\s+){{0,2}}?{verb}\w*\b", head, re.I):
        return text
    return f"{head}, then {verb} {match.group('what')}{match.group('end') or '.'}"


def names_a_step(phrase: str) -> bool:
    """True when ``phrase`` ends with an action noun ("Serial dilution", "Sample addition",
    "Plate washing"): a step's name, as a label before its instruction, not a liquid."""
    words = phrase.lower().split()
    if not words:
        return False
    from plateflow.parse.verbs import NOMINALS  # (verbs is a leaf; imported where used)
    return words[-1] in _lexicon()[1] or words[-1] in NOMINALS
