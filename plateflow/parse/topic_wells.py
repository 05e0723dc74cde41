""""Every well add 35 uL buffer", "to blank well add 50 uL diluent": the wells first, as the
topic, then the verb and its liquid, the word order of a kit translated from Chinese ("每孔加入
35 µL ..."). The readers take a verb's object, then its wells, from after the verb, so each such
clause is said in their order: "add 35 uL buffer to every well".

Only a clause (at the sentence's start or after a comma or semicolon) whose first words are a
destination that ends in "well(s)" (and may narrow them: "To all wells except the blank add
...", "Into all wells including A1 pipette ...", the order a Czech kit says them in), then an
adding verb right before a volume, is rewritten; a fronted "Except blank well," goes with the
destination it narrows ("to each well except blank well"), and "add additional 30 uL" keeps
its word. "The wells add up to 96", "Wells: add 50 µL" (a label the readers know) and "to the
wells, add 50 µL" (the comma order the readers read already) are left alone.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import NUMBER
from plateflow.parse.reagent_lists import list_or_cut

_TOPIC = lazy_re(
    r"(?P<lead>^\s*|[,;]\s+)"
    r"(?P<except>(?:except|excluding|apart\s+from|besides)\s+(?:the\s+)?[^,;:.]{1,40}?,\s*)?"
    r"(?:(?:to|into|in)\s+)?"
    r"(?P<dest>(?:(?:each|every|all|the|all\s+the)\s+)?(?:[\w()-]+\s+){0,6}?wells?)\s+"
    r"(?P<narrow>(?:except|excluding|including|but\s+not)\s+(?:the\s+)?"
    r"(?:[A-Za-z][\w()-]*|[A-P]\d{1,2}(?:\s*(?:and|,)\s*[A-P]\d{1,2})*)(?:\s+wells?)?\s+)?"
    r"(?P<verb>add|dispense|pipette|pipet|load|put)\s+"
    r"(?P<more>(?:an?\s+)?(?:additional|extra|another|further)\s+)?"
    rf"(?P<volume>{NUMBER}\s*(?:µ|μ|u|m)[lL]\b)", re.I)
_LIQUID_END = lazy_re(r"\s*(?:[,;(]|\.(?:\s|$)|\s(?:and|then|to|into|for|in)\s)")
"""Where the liquid's name ends: a comma, a bracketed aside ("(because it has no enzyme)"), the
sentence's end or the next clause's word."""
_CLAUSE_END = lazy_re(r"\s*(?:;|\.(?:\s|$)|\s(?:then|into|for)\s|\s(?:to|in)\s+(?:the|each|all)\s)")
_VERBS = frozenset({"add", "dispense", "pipette", "pipet", "load", "put"})
_NOT_A_PLACE = frozenset({"well", "wells"})
"""A destination that is the bare noun ("Wells add 50 µL") keeps it: no article, no group."""


def _said_in_order(text: str, match: re.Match[str]) -> tuple[str, int]:
    """The clause from ``match`` said verb first, and where its liquid ends in ``text``."""
    rest_start = match.end("volume")
    cut = _LIQUID_END.search(text, rest_start)
    end = cut.start() if cut else len(text.rstrip(" ."))
    if cut and text[end] == ",":  # "100 µl calibrators, positive and negative controls and
        stop = _CLAUSE_END.search(text, rest_start)  # diluted samples": the list is the liquid
        whole = stop.start() if stop else len(text.rstrip(" ."))
        if list_or_cut(text[rest_start:whole].strip()) == text[rest_start:whole].strip():
            end = whole
    liquid = text[rest_start:end].rstrip()
    dest = match.group("dest").strip()
    dest = dest[:1].lower() + dest[1:]  # ("Every well add ...": no longer the first word)
    place = "to " + (dest if re.match(r"(?:each|every|all|the)\b", dest, re.I) else f"the {dest}")
    if match.group("narrow"):  # "To all wells except the blank add ...": the wells narrowed
        place += " " + " ".join(match.group("narrow").split())
    narrowed = match.group("except")
    if narrowed:
        place += " " + narrowed.strip(" ,").lower()
    verb = match.group("verb").lower()
    if not match.group("lead").strip(" \t\n"):  # the sentence's first word again
        verb = verb.capitalize()
    more = match.group("more") or ""
    said = f"{match.group('lead')}{verb} {more}{match.group('volume')}{liquid} {place}"
    return said, len(text[:rest_start]) + len(liquid)


def topic_wells_last(text: str) -> str:
    """``text`` with each "<wells> add <volume> <liquid>" clause said "add <volume> <liquid>
    to <wells>"; other text unchanged."""
    low = text.lower()
    if "well" not in low or not any(verb in low for verb in _VERBS):
        return text  # (most sentences)
    out: list[str] = []
    done = 0
    for match in _TOPIC.finditer(text):
        if match.start() < done or match.group("dest").strip().lower() in _NOT_A_PLACE:
            continue
        said, end = _said_in_order(text, match)
        out.append(text[done:match.start()])
        out.append(said)
        done = end
    if not out:
        return text
    out.append(text[done:])
    return "".join(out)
