"""Lab-note shorthand (separators, "@", "w/", checkboxes) rewritten as plain words."""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.shorthand_units import unitless_shorthand
from plateflow.parse.verbs import ACTIONS, lemma

_SEPARATOR_MARKS = ("·", "•", "|", "->", "→", "=>", "--", "—", "–")
"""The characters of a note's separators (_SEPARATORS): a text with none keeps its words."""


def terse_to_prose(text: str) -> str:
    """Lab-note shorthand as plain words: separators, "@", "w/", checkboxes, leading "+", a
    count before the wash verb and bare numbers whose unit the step fixes."""
    if text.lstrip().startswith("["):
        text = re.sub(r"^\s*\[[ xX✓✔-]?\]\s*", "", text)
    if "->" in text or "→" in text or "=>" in text:
        text = _LINE_ARROW.sub(r"\g<lines> \g<a>-\g<b>", text)
        text = _ARROW_TO.sub(" to ", text)  # "20 ul lysate -> wells": where the liquid goes
    for mark in _SEPARATOR_MARKS:  # (a loop of "in": cheaper than any() of a generator)
        if mark in text:
            text = _SEPARATORS.sub(", ", text)
            break
    if "@" in text:
        text = re.sub(r"\s+@\s*", " at ", text)
    if "w/" in text:
        # ("1 % w/v", "w/w", "v/w": a strength's basis, no "with")
        text = re.sub(r"(?<![/\w])w/(?![vw]\b)\s*", "with ", text)
    if text.lstrip().startswith("+"):
        text = re.sub(r"^\s*\+\s*(?=\d)", "add ", text)
    if "/w" in text:
        text = re.sub(r"(?<=[lL])\s*/\s*w\b", "/well", text)  # "100 ul/w": per well
    if "dup" in text:
        text = re.sub(r"\bdupl?\.?(?=\s|,|$)", "in duplicate", text)  # "dup", "dupl."
    if "trip" in text:
        text = re.sub(r"\btripl?\.?(?=\s|,|$)", "in triplicate", text)
    if "ea" in text:
        # "100ul ea. well", "150 ul acid ea.": a notebook's "each" (well)
        text = _EACH_WELL.sub("each", text)
        text = _EACH_END.sub("per well", text)
    # "3x wash 300", "read 450/540": the count after the verb, the units the step's kind fixes
    text = unitless_shorthand(text)
    if "haker" in text:
        # "50 µL stop, shaker 3' @ 500 rpm": the instrument's name as the note's verb
        text = _SHAKER_VERB.sub(lambda m: m.group(0)[:5], text)
    for word in _BARE_TARGET_WORDS:
        if word in text:
            # "200 µL TMB all wells", "50 µl stop every well": a note's target without its "to"
            text = _BARE_TARGET.sub(_to_target, text)
            break
    if "," in text:
        # "50 ul plasma per well, A-H x cols 1-3": the liquid's wells after a comma, no "to"
        text = _BARE_BLOCK.sub(_to_block, text)
    if " + " in text:
        # "flick + wash 3x": two actions joined by "+" ("std + smp" stays one liquid)
        text = _PLUS_VERB.sub(_plus_verb, text)
    return text.strip(" ,")


_ARROW_TO = lazy_re(
    r"(?<![A-Pa-p]\d)(?<![A-Pa-p]\d\d)(?<!\s)\s*(?:->|→|=>)\s*(?=(?:(?:all|each|every|the|its|their)\s+)?"
    r"(?:wells?|plates?|cols?\.?|columns?|rows?|[A-P]\d{1,2}|all)\b)", re.I)
"""An arrow before where the liquid goes ("20 ul lysate -> wells", "160 ul buffer -> all",
"-> cols 3-12"), the word "to"; an arrow between wells ("A1 -> B1") is a move of its own."""
_EACH_WELL = lazy_re(r"\b[eE]a\.?(?=\s+wells?\b)")
_EACH_END = lazy_re(r"(?<=[A-Za-z)]\s)[eE]a\.(?=\s*(?:[,;)]|$|->|→|\n))")
"""A notebook's "ea." after the liquid: per well ("125ul CV ea.", "50 µl stop ea.,")."""
_PLUS_VERB = lazy_re(r"\s+\+\s+(?=(?P<word>[A-Za-z]+))")


def _plus_verb(match: re.Match[str]) -> str:
    verb = lemma(match.group("word"))
    return " and " if verb is not None and verb in ACTIONS else match.group(0)


_SHAKER_VERB = lazy_re(r"(?:^|(?<=,\s)|(?<=;\s))[sS]haker(?=\s+\d+(?:[.,]\d+)?\s*"
                       r"(?:'|′|s\b|secs?\b|seconds?\b|min|h\b|hrs?\b))")
"""A note's "shaker" before its time: the shake ("shaker 5' @ 500 rpm"); "shaker 400 rpm"
names the shaking of the wait it stands in."""
def _to_target(match: re.Match[str]) -> str:
    return f"{match.group('lead')} to {match.group('all')}"


def _to_block(match: re.Match[str]) -> str:
    block = match.group("block")
    if block[:1].isupper() and not block[1:2].isdigit():
        block = f"rows {block}"  # "A-D x cols 1-6": the letters are rows, as "rows A-D"
    return f"{match.group('lead')} to {block}"


_BARE_TARGET_WORDS = (" all well", " every well", " each well", " all the well")
_BARE_TARGET = lazy_re(
    r"(?P<lead>\d\s*(?:[µμu]l|ml)\b(?:\s+(?!(?:to|into|in|of|per|from|on|and|or|with|at)\b)"
    r"[\w+/.%-]+){1,4})\s+(?P<all>(?:all|every|each)\s+(?:the\s+)?wells?\b)", re.I)
"""A volume, its liquid's name and a bare "all wells" after it (no preposition between)."""
_BARE_BLOCK = lazy_re(
    r"(?P<lead>\d\s*(?:[µμu]l|ml)\b(?:\s+(?!(?:to|into|in|of|from|on|and|or|with|at)\b)"
    r"[\w+/.%-]+){1,4})\s*,\s*(?P<block>(?:rows?\s+)?[A-P]\s*[-–]\s*[A-P]\s*[x×,]\s*"
    r"(?:cols?\.?|columns?)\s*\d|[A-P]\d{1,2}\s*[-–:]\s*[A-P]\d{1,2}\b|"
    r"(?:cols?\.?|columns?|rows?)\s+(?:[A-P]|\d{1,2})\b)")
"""A volume and its liquid, then after a comma the block of wells it goes to ("50 ul PPP
per well, A-H x cols 1-3", "20 ul std, A1-B12", "10 ul blank, cols 11-12")."""
_SEPARATORS = lazy_re(r"\s+(?:·|•|\||->|→|=>|--)\s*|(?<!\d)\s+[—–]\s+(?!\d)")
_LINE_ARROW = lazy_re(r"\b(?P<lines>columns?|cols?\.?|rows?)\s+(?P<a>\d{1,2}|[A-P])\s*(?:->|→)\s*"
                      r"(?P<b>\d{1,2}|[A-P])\b")
"""A range of lines written with an arrow ("columns 1 -> 7", "rows A → D"): no separator."""


_NAMED_VOLUME_NEXT = lazy_re(
    r"\s*(?P<name>[A-Za-z][\w/+-]*(?:\s+[A-Za-z][\w/+-]*)?)\s+\d[\d.,]*\s*(?:[µμu]l|ml)\b",
    re.I)
"""A name, then its volume ("TMB 100ul", "stop soln 50 ul"): a note's addition after "then"."""
_WORDS_OF_A_CLAUSE = lazy_re(
    r"\b(?:\w+(?:ed|ing)|with|of|to|in|at|by|for|from|is|are|was|were|gets?|got|receives?|"
    r"takes?|gives?|needs?|uses?)\b", re.I)
"""Words no liquid's name holds before its volume: "(then) started with 10 µL", "(then) get
50 µL more" are clauses."""


def named_volume_first(text: str) -> bool:
    """True when ``text`` opens with a liquid's name and its volume ("TMB 100ul, 10 min RT"):
    a note's next addition after "then", not the words of a clause."""
    named = _NAMED_VOLUME_NEXT.match(text)
    return named is not None and not _WORDS_OF_A_CLAUSE.search(named.group("name"))
