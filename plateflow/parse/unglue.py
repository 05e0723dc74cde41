"""Text whose spaces were stripped ("2.Add50ul/wellofantibodyandincubatefor2hrs.").

Some web pages and PDF pastes lose every space between words. Such a text is recognized by
how much of it stands in long letter runs, and each run is cut back into words by the
cheapest sequence of known words (lexicon/words.yaml, with plurals and -ed/-ing forms
derived); numbers are set apart from words, a unit stays with its number ("50ul"), and a
list number gets its space ("2. Add"). Ordinary text is returned unchanged.
"""

from __future__ import annotations

import re
import string
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

GLUED_SHARE = 0.35
"""A text is glued when this share of its letters stands in runs of 15 letters or more
(real words that long are rare: 'tetramethylbenzidine' is one)."""
LONG_RUN = 15
GLUED_LETTERS_PER_TOKEN = 10
_COMMON_COST, _LAB_COST = 4.0, 5.0
_FORM_COST = 0.5
"""A derived form (plates, washed, competing) costs a little more than its word."""
_UNKNOWN_BASE, _UNKNOWN_PER_CHAR = 9.0, 2.0
MAX_WORD = 24
MAX_RUN = 400

_LONG_LETTERS = lazy_re(rf"[A-Za-z]{{{LONG_RUN},}}")
"""The runs of ASCII letters at least LONG_RUN long (greedy from a run's first letter: whole
runs)."""
_TOKEN = lazy_re(r"[A-Za-z]+|\d+(?:[.,:]\d+)*|\s+|.", re.S)
_UNITS = frozenset({"ul", "µl", "ml", "nl", "l", "nm", "mg", "ng", "pg", "ug", "µg", "g",
                    "mm", "um", "µm", "m", "mol", "x", "h", "hr", "hrs", "min", "mins",
                    "s", "sec", "secs", "rpm", "c", "f", "kda", "u", "iu", "eu", "st", "nd",
                    "rd", "th", "d", "w", "v"})
_CAMEL = lazy_re(r"(?<=[a-z])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z]{2})")


@cache
def _costs() -> dict[str, float]:
    table = lexicon("words.yaml")
    costs: dict[str, float] = {}
    for tier, cost in (("lab", _LAB_COST), ("common", _COMMON_COST)):
        for word in table.get(tier) or []:
            word = str(word).lower()
            forms = {word: cost}
            extra = cost + _FORM_COST
            if len(word) > 2:
                stem = word[:-1] if word.endswith("e") else word
                for form in (word + "s", word + "es", stem + "ed", stem + "ing", word + "d",
                             word + "ly", stem + "ation"):
                    forms.setdefault(form, extra)
                if word.endswith("y"):
                    forms.setdefault(word[:-1] + "ies", extra)
            for form, value in forms.items():
                costs[form] = min(costs.get(form, value), value)
    return costs


_ASCII_LETTERS = string.ascii_letters.encode("ascii")


def ascii_letter_count(text: str) -> int:
    """How many characters of ``text`` are ASCII letters (what ``[A-Za-z]`` matches), counted
    on its UTF-8 bytes in C: a non-ASCII character's bytes are all >= 0x80, never a letter
    (a regex's list of words cost a string per word)."""
    raw = text.encode("utf-8", "surrogatepass")  # a lone surrogate is a character too
    return len(raw) - len(raw.translate(None, _ASCII_LETTERS))


def is_glued(text: str) -> bool:
    """Whether the text lost the spaces between its words (most letters in long runs)."""
    letters = ascii_letter_count(text)
    if letters < 40 or letters < GLUED_LETTERS_PER_TOKEN * len(text.split()):
        return False  # ordinary words average five or six letters between spaces
    return sum(map(len, _LONG_LETTERS.findall(text))) / letters >= GLUED_SHARE


def split_run(run: str) -> list[str]:
    """The cheapest cut of one run of letters into known words (an unknown stretch costs
    by its length, so a name missing from the table stays whole between known words)."""
    costs = _costs()
    low = run.lower()
    n = len(low)
    best = [0.0] + [float("inf")] * n
    back = [0] * (n + 1)
    for end in range(1, n + 1):
        for start in range(max(0, end - MAX_WORD), end):
            if best[start] == float("inf"):
                continue
            piece = low[start:end]
            cost = costs.get(piece)
            if cost is None:
                cost = _UNKNOWN_BASE + _UNKNOWN_PER_CHAR * len(piece)
            if best[start] + cost < best[end]:
                best[end], back[end] = best[start] + cost, start
    words: list[str] = []
    end = n
    while end > 0:
        start = back[end]
        words.append(run[start:end])
        end = start
    return _join_unknown(words[::-1], costs)


def _join_unknown(words: list[str], costs: dict[str, float]) -> list[str]:
    """Neighbouring unknown pieces are one unknown word."""
    out: list[str] = []
    for word in words:
        if out and word.lower() not in costs and out[-1].lower() not in costs:
            out[-1] += word
        else:
            out.append(word)
    return out


def _words(run: str) -> list[str]:
    costs = _costs()
    pieces: list[str] = []
    for part in _CAMEL.split(run):
        if part.isupper() and len(part) <= 6:
            pieces.append(part)  # an acronym: TMB, ELISA, PBS
        elif len(part) > MAX_RUN:
            pieces.append(part)  # no sentence glues this many letters: not words, left alone
        elif part:
            words = split_run(part)
            if len(part) < LONG_RUN and any(w.lower() not in costs for w in words):
                words = [part]  # a short run is cut only into known words ("stripped" stays)
            pieces.extend(words)
    return pieces


def _unit_prefix(run: str) -> str:
    """The unit a run of letters after a number starts with ("ulPBS", "xwith", "hrs")."""
    costs = _costs()
    low = run.lower()
    for size in range(min(4, len(low)), 0, -1):
        unit, rest = low[:size], low[size:]
        if unit in _UNITS and (not rest or rest in costs or run[size:size + 1].isupper()
                               or all(w.lower() in costs for w in split_run(rest))):
            return unit
    return ""


def unglue(text: str) -> str:
    """``text`` with the spaces between its words restored on each glued line."""
    if not is_glued(text):
        return text
    return "".join(_unglue_line(line) if is_glued(line) else line
                   for line in text.splitlines(keepends=True))


def _unglue_line(text: str) -> str:
    out: list[str] = []
    last = ""  # the kind of the last piece: "word", "number", "space" or "mark"
    for match in _TOKEN.finditer(text):
        token = match.group(0)
        if token.isspace():
            out.append(token)
            last = "space"
        elif token[0].isdigit():
            if last == "word":
                out.append(" ")
            out.append(token)
            last = "number"
        elif token[0].isalpha():
            if last == "number":
                unit = _unit_prefix(token)
                if unit:
                    out.append(token[:len(unit)])  # "50ul", "4x", "2hrs": kept with the number
                    token = token[len(unit):]
                    last = "unit"
            words = _words(token) if token else []
            for word in words:
                if last in {"word", "number", "unit"} or (last == "mark" and out[-1] in ".,;:)%"):
                    out.append(" ")
                out.append(word)
                last = "word"
        else:
            if token == "." and last == "number" and len(out) >= 2 and (
                    out[-2].isspace() or out[-2] == ""):
                out.append(". ")  # "2.Add": a list number
                last = "space"
                continue
            if token == "(" and last in {"word", "unit"}:
                out.append(" ")
            out.append(token)
            last = "mark"
    return "".join(out)
