"""Sentences of a protocol text: where a block of lines splits into sentences.

The second stage of reading (lines -> sentences -> clauses -> frames -> steps).  A
:class:`Sentence` keeps its 1-based line and 0-based offsets into the source, so each
step can point back to where it came from; :func:`_split_sentences` cuts one block at
sentence ends, never after an abbreviation, an initial or inside a decimal, and before
a capitalised verb glued to the sentence before it ("... overnight Add the ...").
"""

from __future__ import annotations

import re
import string
from dataclasses import dataclass, field
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.verbs import is_verb_start

_ABBREVIATIONS = frozenset({
    "e.g", "i.e", "eg", "ie", "cat", "no", "nos", "approx", "vs", "fig", "figs", "ca", "cf",
    "dr", "inc", "ltd", "co", "st", "ref", "vol", "conc", "temp", "al", "resp", "max", "mr",
    "ms", "prof", "dept", "univ", "lot", "cat.no", "ver", "v", "tel", "ext", "corp",
    "min.", "sect", "sec", "approx.",
    # German, French and Spanish kit texts ("Standard, Leerwert bzw. Probe", "env. 30 min",
    # "aprox. 5 min"): no sentence ends after these either
    "bzw", "z.b", "zb", "ggf", "evtl", "d.h", "inkl", "vgl", "sog", "u.a", "s.o",
    "env", "p.ex", "aprox", "p.ej",
    "es", "ecc",  # Italian "(es. 25 ml + 475 ml)", "ecc."
    "ex", "obs",  # Portuguese "(ex. 1:10)", "Obs. Não ..."
})


@cache
def _table_abbreviations() -> frozenset[str]:
    """The abbreviations the language tables spell out with their full stop ("incub.",
    "centrif.", "éch."; ``lexicon/languages_*.yaml``), lower case without that stop: a
    notebook's "incub. 20 min TA" is one sentence (the tables are read for every text's
    language already)."""
    from plateflow.parse.language import table_words  # here: language imports the readers

    return frozenset(word[:-1] for word in table_words() if word.endswith(".") and
                     word[:-1].replace(".", "").isalpha())


def _is_abbreviation(word: str) -> bool:
    word = word.lower().rstrip(".")
    return word in _ABBREVIATIONS or word in _table_abbreviations()


_SENTENCE_END = lazy_re(
    # (?=...): the first character of every branch, so that most letters fail at once
    r"(?=[\"')\]*_\sA-Z])(?:"
    r"(?<=[.!?])[\"')\]*_]*\s+(?=[\"'(\[_]*[A-Z0-9•*]|$)"
    r"|(?<=[a-z]{2}[.!?])(?=[A-Z][a-z])"
    r"|(?<!\s)\s+(?=(?:Note|NOTE|Notes|NOTES|Caution|CAUTION)\s*:))"
)
"""Where a sentence may end (also after or before emphasis: "... plate.** For each", ". _It is").
Each run of spaces is entered only at its start (the
look-behinds), so a long run of spaces costs one scan, not one per space."""

_RANGE_END = lazy_re(r"\d+(?:[.,]\d+)?(?![.)]\s+[A-Z])|[A-P]\d")
"""What follows an ellipsis that joins the two ends of a range, not a sentence end (a list
number, "... 30... 4. Add", starts the next sentence)."""
_SERIES_ITEM = lazy_re(r"(?P<prefix>[A-Z][A-Za-z]{0,3})\d{1,3}\b")
"""A numbered item of a series ("S7", "Std8", "T12") after an ellipsis."""


def _series_ends(before: str, raw: str, after: int) -> bool:
    """An ellipsis between two items of one numbered series ("S0 ... S7", "Std1 ... Std8"): the
    item after it has the prefix of an item shortly before it."""
    item = _SERIES_ITEM.match(raw, after)
    return bool(item) and bool(re.search(rf"\b{item.group('prefix')}\d", before[-40:]))


_LOWER_START = lazy_re(r"(?<=[A-Za-z0-9)\]][.!?])[ \t]+(?=[a-z]{2})")
"""A full stop and a lower-case word after it: a chat's or a note's next sentence when the
word is a verb ("... the SA plates. wash it 3x 300ul ...")."""


_OBJECT_NEXT = lazy_re(
    r"[a-z-]+[ \t]+(?:(?:it|them|the|a|an|each|all|every|this|that|these|those|both|your|"
    r"plates?|wells?)\b|\d)")
"""A word and the start of its object: "wash it", "add 100", "read the plate"."""
_SECOND_WORD = lazy_re(r"\s*\S+\s+\S")
"""A text's first word and the first character of its second: a prefix of the text holds two
words (``len(prefix.split()) >= 2``) exactly when it reaches this match's end."""


def _lower_case_starts(raw: str) -> list[int]:
    """Where a sentence written in lower case starts with its verb after a full stop (no
    abbreviation before the stop: "e.g. wash buffer", "approx. add" go on)."""
    cuts = []
    # where a prefix of ``raw`` first holds two words, found once: splitting the prefix before
    # each match instead was quadratic on one long line (1.1 s at 50 kB)
    second = _SECOND_WORD.match(raw)
    two_words = second.end() if second else len(raw) + 1
    for match in _LOWER_START.finditer(raw):
        word = _trailing_word(raw[max(0, match.start() - _WINDOW):match.start()])
        if word and _is_abbreviation(word):
            continue
        rest = raw[match.end():match.end() + 60]
        # the verb's object follows it ("wash it 3x", "add 100 ul"); "det. mix to each well",
        # "Det. mix: X + Y" name an abbreviated liquid, they are not two sentences
        if _OBJECT_NEXT.match(rest) and match.start() >= two_words and \
                is_verb_start(rest):
            cuts.append(match.end())
    return cuts


_END_MARKS = (".", "!", "?")
_NOTE_WORDS = ("Note", "NOTE", "Caution", "CAUTION")
"""What _SENTENCE_END needs: one of these marks before another character, or one of these
words (its last branch)."""


_GLUED_VERB_WORDS = ("Add", "Coat", "Remove", "Wash", "Incubate", "Aspirate", "Pipette",
                     "Dispense", "Read", "Block", "Mix", "Shake", "Seal", "Cover", "Dilute",
                     "Prepare", "Transfer", "Discard", "Decant", "Dump", "Repeat", "Stop")


_GLUED_VERB_WORD = lazy_re("|".join(map(re.escape, _GLUED_VERB_WORDS)))
"""One of the verbs anywhere (a search for capitals in C: faster than a test per word)."""
_GLUED_VERB = lazy_re(
    rf"(?<=[a-z0-9)\]])\s+(?=(?:{'|'.join(_GLUED_VERB_WORDS)})\s+"
    r"(?:(?:the|a|an|each|all)\b|\d))"
)
"""A verb in capitals that starts a glued sentence: "... overnight Add the ..." (the article
is a whole word: "Master Mix according to" is no new sentence)."""


@dataclass
class Sentence:
    """One sentence (or table row) of the source, cleaned text plus its source span."""

    raw: str
    line: int
    start: int
    end: int
    block: int
    kind: str  # "list" | "para" | "table"
    heading: str = ""
    cells: list[str] = field(default_factory=list)
    note: bool = False
    first_in_block: bool = False
    mark: str = ""  # the list mark of its item ("1.", "-", "b)"), empty outside lists


@dataclass
class Segmented:
    """The result of :func:`segment`: a title and the sentences in reading order."""

    title: str
    title_line: int | None
    sentences: list[Sentence]
    headings: list[tuple[int, str]]


_WINDOW = 80
"""Characters before a sentence end that decide whether it is an abbreviation or an initial."""


def _trailing_word(before: str) -> str:
    """The abbreviation candidate ending ``before``: ``"e.g"`` of ``"... e.g."``, else ''.

    The longest tail of letters and dots that starts with a letter and ends with a dot,
    without that final dot, found in one backward scan; accented letters count (a French
    notebook's "éch.").
    """
    if not before.endswith("."):
        return ""
    k = len(before) - 1
    while k > 0 and (before[k - 1] == "." or before[k - 1] in string.ascii_letters or
                     (before[k - 1] > "\x7f" and before[k - 1].isalpha())):
        k -= 1
    while k < len(before) - 1 and before[k] == ".":
        k += 1
    return before[k:-1] if k < len(before) - 1 else ""


_BRACKET_TAIL = 24
"""Characters after a full stop within which a bracket opened before it must close for the
stop to be an abbreviation's ("(res. A1)", "(tube rack pos. B2)")."""


def _inside_short_bracket(raw: str, window_start: int, position: int, after: int) -> bool:
    """A full stop inside a bracket that opened shortly before it (after a short word) and
    closes a few characters after it, with no other stop between: "(res. A1)", "(rack
    pos. 4)", "(col. 12)" abbreviate a word of a source remark, they end no sentence (the
    remark split off left "buffer (res" as a reagent and "A1) into ..." as a step)."""
    opened = raw.rfind("(", window_start, position)
    if opened < 0 or ")" in raw[opened:position]:
        return False
    word = raw[:position].rstrip(".")
    word = word[len(word.rstrip(string.ascii_letters)):]
    if not word or len(word) > 6 or not word.islower():
        return False
    tail = raw[after:after + _BRACKET_TAIL]
    closing = tail.find(")")
    return closing >= 0 and not any(mark in tail[:closing] for mark in "(.!?")


def _split_sentences(raw: str) -> list[tuple[int, int]]:
    """Sentence boundaries inside one block, respecting abbreviations and decimals."""
    cuts = [0]
    # every end needs a mark with a character after it, or a note word: a list item that
    # ends at its only full stop ("Add 100 µL of X to each well.") needs no pattern at all
    inner = raw[:-1]
    ends = _SENTENCE_END.finditer(raw) if any(map(inner.__contains__, _END_MARKS)) or any(
        map(raw.__contains__, _NOTE_WORDS)) else ()
    for match in ends:
        position = match.start()
        # only the word before the cut matters: look at a bounded window, never the whole
        # prefix (re-reading the prefix for every sentence end is quadratic in the block)
        window_start = max(0, position - _WINDOW)
        before = raw[window_start:position].rstrip("\"')] ")
        word = _trailing_word(before)
        if word and _is_abbreviation(word):
            continue
        if _inside_short_bracket(raw, window_start, position, match.end()):
            continue  # "(res. A1)", "(pos. 3)": an abbreviation in a remark that closes soon
        if before.endswith("..") and before.rstrip(". ")[-1:].isdigit() and _RANGE_END.match(
                raw, match.end()):
            continue  # "1000 ... 15.6 ng/mL", "A1 .. H1": an ellipsis between two ends
        if before.endswith("..") and _series_ends(before, raw, match.end()):
            continue  # "S0 in row A ... S7 in row H": the first and the last of a series
        if len(before) >= 2 and before[-1] == "." and "A" <= before[-2] <= "Z" and (
                (len(before) == 2 and window_start == 0) or
                (len(before) > 2 and (before[-3].isspace() or before[-3] == "("))):
            continue  # an initial ("M. Fitzpatrick")
        cuts.append(match.end() if match.end() > position else position)
    if ". " in raw:
        cuts.extend(_lower_case_starts(raw))
    # the pattern is case-sensitive, and its verb follows a character and a space: a verb at
    # the very start of the block (the usual "Add ...") is no reason to run it
    if _GLUED_VERB_WORD.search(raw, 2):
        for match in _GLUED_VERB.finditer(raw):
            cuts.append(match.end())
    cuts = sorted(set(cuts))
    bounds = []
    for index, cut in enumerate(cuts):
        end = cuts[index + 1] if index + 1 < len(cuts) else len(raw)
        if end > cut:
            bounds.append((cut, end))
    return bounds
