"""Labware and pipettes in the text: context for the robot, never a liquid to dispense.

"Load a 384-well plate on slot 1", "Mount the P20 single-channel pipette" and "Using the
P300 multichannel, add ..." describe the deck; the names are words in
``lexicon/labware.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.verbs import ACTIONS, lemma


@cache
def _lexicon() -> dict[str, re.Pattern[str]]:
    data = lexicon("labware.yaml")
    # longest first, a tie by its text (not the set's order: one pattern, so one cache entry)
    nouns = "|".join(r"[\s-]+".join(map(re.escape, n.split()))
                     for n in sorted(set(data["nouns"]), key=lambda n: (-len(n), n)))
    models = "|".join(data["models"])
    fronted = "|".join(r"\s+".join(map(re.escape, f.split()))
                       for f in sorted(data["fronted"], key=len, reverse=True))
    return {
        # the phrase ends with a labware noun or names a pipette model
        "labware": re_compile(rf"(?:(?<![\w-])(?:{nouns})\s*$|(?<!\w)(?:{models})(?!\w))", re.I),
        "fronted": re_compile(rf"^\s*(?:{fronted})\s+(?P<what>[^,;:]{{1,80}}?)\s*,\s*", re.I),
        "fronted_bare": re_compile(rf"^\s*(?:{fronted})\s+(?P<rest>[^;:]{{1,120}})", re.I),
    }


@cache
def vessel_adjectives() -> frozenset[str]:
    """Words that describe a vessel ("clean", "dry", "sterile"): ``vessel_adjectives``."""
    data = lexicon("labware.yaml")
    return frozenset(str(w).lower() for w in data["vessel_adjectives"])


def is_labware(phrase: str) -> bool:
    """True when ``phrase`` names labware or a pipette, not a liquid."""
    text = phrase.strip().rstrip(".;,")
    return bool(text) and bool(_lexicon()["labware"].search(text))


def strip_fronted_instrument(text: str) -> str:
    """"Using the P300 multichannel, add 20 µL ..." -> "add 20 µL ..." (the tool is context).

    Only an opening phrase that names labware goes; "With gentle agitation, ..." stays.
    """
    bare = _lexicon()["fronted_bare"].match(text)
    if bare is not None:
        # "With the multichannel take 100 µL ...", "Using a P300 pipette add 50 µL ..., then
        # ...": the tool ends where a step verb starts the instruction (a comma may follow)
        words = bare.group("rest").split(" ")
        for count in range(min(5, len(words) - 1), 0, -1):  # (the longest tool first)
            tool = " ".join(words[:count]).rstrip(",")
            if ACTIONS.get(lemma(words[count]) or "") and is_labware(tool):
                return text[bare.start("rest") + len(" ".join(words[:count])):].lstrip()
    match = _lexicon()["fronted"].match(text)
    if match and is_labware(match.group("what")) and not _VOLUME.search(match.group("what")):
        return text[match.end():]
    if "with " in text or "using " in text:
        # "Add with the multichannel pipette 200 µL dye ...": the tool between the verb and
        # the quantity is context too
        inner = _INNER_TOOL.search(text)
        if inner and is_labware(inner.group("what")):
            return f"{text[:inner.start()].rstrip()} {text[inner.end():].lstrip()}"
    return text


_VOLUME = lazy_re(r"\d\s*(?:µ|μ|u|m|n)[lL]\b")
_INNER_TOOL = lazy_re(
    r"(?<=\w)\s+(?:with|using)\s+(?:(?:the|a|an)\s+)?(?P<what>(?:[\w-]+\s+){0,3}?[\w-]+)"
    r"\s*,?(?=\s+\d)", re.I)
"""A tool named between a verb and its quantity ("add using a P200 multichannel 50 µL ...")."""


_TRAILING_MANNER = lazy_re(
    r"(?:\s*(?:,\s*)?(?:over\s?night|o/n|(?:in\s+(?:the\s+)?)?(?:usual|standard|normal)\s+"
    r"(?:manner|way)|as\s+usual|at\s+[^\s°]+\s*(?:°\s*)?C\b|for\s+\S+\s+\w+\b|"
    r"at\s+room\s+temperature))+\s*$", re.I)
"""When and how after the labware ("..., overnight, in usual manner"); each part of it can be
split one way only (whitespace before a comma, a value before its unit), so that a long run
of these words and spaces that fails at the end is not tried in exponentially many ways."""


def names_only_labware(phrase: str) -> bool:
    """"Nunc plates overnight, in usual manner": the object of "coat" is the labware, with
    when and how; the liquid is not named."""
    return is_labware(_TRAILING_MANNER.sub("", phrase.strip().rstrip(".;,")))


_POSITION = lazy_re(
    r"^(?P<holder>.*?)\.?\s+(?:(?:well|pos(?:ition)?\.?|no\.?|#)\s*)?(?:[A-Pa-p]\d{1,2}|\d{1,2})$",
    re.I)
"""A holder and a position at the end of a remark: "res. A1", "tube rack A2", "well 1"."""


@cache
def _source_abbreviations() -> frozenset[str]:
    return frozenset(str(w).lower() for w in lexicon("labware.yaml")["source_abbreviations"])


def is_source_remark(body: str) -> bool:
    """True when a bracket's ``body`` says where the liquid is drawn from: a labware name or
    its short form and a position ("res. A1", "rack A2", "tube rack B3", "reservoir well 1",
    "from trough 2"), no part of the liquid's name ("assay buffer (res. A1)")."""
    match = _POSITION.match(body.strip())
    if not match:
        return False
    holder = re.sub(r"^(?:from|in)\s+|^(?:the\s+)", "", match.group("holder").strip(), flags=re.I)
    holder = re.sub(r"^the\s+", "", holder, flags=re.I)
    return bool(holder) and (holder.lower().rstrip(".") in _source_abbreviations()
                             or is_labware(holder))
