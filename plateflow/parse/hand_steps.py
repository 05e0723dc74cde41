"""Hand steps of the plate: "invert the plate and blot it on paper towels", "spin the plate".

Some plate handling in a protocol is done by a person whatever the robot: blotting,
tapping dry, a plate spin, peeling off a seal.  Read in the middle of the run (after the
robot's first step), such a clause is a :class:`~plateflow.model.protocol.HandStep` in
its place, so that the compiler pauses there and asks for it instead of the parser dropping
it, listing it among the preparations or folding it into a wash without a word.  Which
clauses are hand steps is data (``lexicon/hand_steps.yaml``); the clauses of one sentence
that are hand work make one step ("Invert the plate" and "blot it" are one request).

A blot or tap inside a wash's own sentence that describes each cycle ("Wash 5 times; tap
dry on tissue") stays the wash's emptying, which the robot does by aspirating; one that
the text does once after the wash ("then tap the plate dry", "after the last wash, blot")
is a hand step.  A seal taken off a plate that an earlier step covered is the end of that
cover (the compiler lifts its lid), not a hand step.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import HandStep, IncubateStep, LidStep, WashStep
from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

__all__ = ["hand_kind", "hand_tail", "instruction_of", "is_hand_clause", "join_hand",
           "whole_sentence"]

_MARK = lazy_re(r"\s*\(by hand[^()]*\)", re.I)
"""What structured.txt adds to a hand step ("(by hand: the robot pauses)"): read back, the
instruction is the same."""


def instruction_of(clause: str) -> str:
    """The person's instruction as a hand step keeps it: the clause without the listing's
    mark or closing punctuation, with a capital."""
    text = " ".join(_MARK.sub("", clause).split()).strip(" .,;")  # (a sentence's lines joined)
    return text[:1].upper() + text[1:]


@cache
def _table() -> dict:
    data = lexicon("hand_steps.yaml")
    patterns = [*data["steps"].values(), data["with_a_hand_step"]]
    return {"steps": {name: re_compile(p, re.I) for name, p in data["steps"].items()},
            **{key: re_compile(data[key], re.I)
               for key in ("with_a_hand_step", "remark", "once_after_a_wash")},
            # one search that tells most clauses (no hand word at all) from the rest
            "any": re_compile("|".join(f"(?:{p})" for p in patterns), re.I)}


def hand_kind(text: str) -> str | None:
    """The hand-step entry ``text`` matches ("blot", "spin", ...), or None."""
    table = _table()
    if not table["any"].search(text):
        return None
    for name, pattern in table["steps"].items():
        if pattern.search(text):
            return name
    return None


_CUT = lazy_re(r"[;,]\s*|\s+(?:and\s+)?(?:then\s+)?(?=after\s+(?:the\s+)?(?:last|final)\b)|"
                  r"\s+(?:and\s+)?then\s+", re.I)


def hand_tail(clause: str) -> int:
    """Where the hand work of ``clause`` begins when another step comes first in it ("Wash
    5x with 300 µL; after the last wash tap the plate on paper towels": the tap), else 0.

    The cut is the last ``;``/``,``, "then" or "after the last ..." before the hand words,
    so the first part is read as it always was."""
    table = _table()
    if not table["any"].search(clause):
        return 0
    found = [m.start() for p in (*table["steps"].values(), table["with_a_hand_step"])
             if (m := p.search(clause))]
    if not found or min(found) == 0:
        return 0
    cuts = [m.end() for m in _CUT.finditer(clause, 0, min(found))]
    return cuts[-1] if cuts else 0


def _covered_before(ctx: ParseContext) -> bool:
    """An earlier step put a lid or seal on the plate (its removal is that step's end)."""
    for draft in ctx.drafts:
        step = draft.step
        if (isinstance(step, IncubateStep) and step.covered) or (
                isinstance(step, LidStep) and step.action == "on"):
            return True
    return False


def is_hand_clause(ctx: ParseContext, clause: str, sentence: str, start: int) -> bool:
    """Whether ``clause`` of ``sentence`` (which starts at ``start``) is a hand step of the
    plate (module doc)."""
    if not ctx.plate_phase or not ctx.drafts:
        return False  # before the robot's first step: preparing the plate, a manual step
    table = _table()
    kind = hand_kind(clause)
    if kind is None:
        if not (table["with_a_hand_step"].search(clause) and hand_kind(sentence)):
            return False
        kind = hand_kind(sentence)
    if table["remark"].search(sentence):
        return False
    if kind == "seal off" and _covered_before(ctx):
        return False
    # (in a wash's own sentence, without "then" or "after the last wash": each cycle's)
    return not (kind in {"blot", "tap dry"} and _wash_of_the_sentence(ctx, start)
                and not table["once_after_a_wash"].search(sentence))


def _wash_of_the_sentence(ctx: ParseContext, start: int) -> bool:
    """The step read last is a wash from the same sentence (at ``start``)."""
    last = ctx.drafts[-1]
    return isinstance(last.step, WashStep) and last.span.start == start


def whole_sentence(clauses: list[str]) -> bool:
    """Every clause of the sentence is hand work: the step's instruction is the sentence as
    the text writes it (in its own language: a person reads it, not a translation)."""
    table = _table()
    return all((hand_kind(c) or table["with_a_hand_step"].search(c)) and not hand_tail(c)
               for c in clauses)


def join_hand(ctx: ParseContext, clause: str, start: int, sentence: str = "") -> bool:
    """Add ``clause`` to the hand step the same sentence (at ``start``) began; False when
    the last step is no hand step of this sentence.  A step that holds the whole
    ``sentence`` already takes nothing more."""
    if not ctx.drafts:
        return False
    last = ctx.drafts[-1]
    if not isinstance(last.step, HandStep) or last.span.start != start:
        return False
    if sentence and last.step.instruction == instruction_of(sentence):
        return True
    said = instruction_of(clause)
    last.step.instruction = f"{last.step.instruction} and {said[:1].lower()}{said[1:]}"
    return True
