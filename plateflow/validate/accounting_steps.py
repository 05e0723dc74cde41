"""Source accounting (:mod:`plateflow.validate.accounting`) of what a procedure sentence
says about the steps made from it beyond their numbers.

* ``source.shaking_ignored`` (warning): the sentence says the plate is shaken, with no
  speed read, and its incubation is static;
* a quantity that stands in the instruction of a hand step made from the sentence ("Robot
  will pause for 2 minutes for the user to tap the plate dry") is the person's, shown in
  the robot's pause: the warning says it became that pause (the robot waits for the person
  and does not time it), where it said the value was used by no step (review23 F12).
"""

from __future__ import annotations

from typing import Any

from plateflow.model.protocol import HandStep
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.validate.findings import Finding, Location

_SHAKING = re_compile(r"\b(shak(er|ing|en)|orbital)\b")
_NOT_SHAKING = re_compile(r"\b(without|no|do not|don't|not)\s+(shak|agitat)")


def shaking_ignored(text: str, line: int, own: list[tuple[int, Any]]) -> list[Finding]:
    """The warning for a sentence (``text`` from 1-based ``line``) that shakes the plate
    while its steps ``own`` ((index, step) made from it) incubate it static."""
    low = text.lower()
    if not _SHAKING.search(low) or _NOT_SHAKING.search(low):
        return []
    incubations = [(i, s) for i, s in own if s.op == "incubate"]
    if not incubations or any(s.op == "shake" for _, s in own):
        return []
    if any(s.shake_rpm is not None for _, s in incubations):
        return []
    index, _ = incubations[0]
    # No speed in the text: the user must say how fast (a warning); a stated speed the
    # step lacks is an error of the quantity check.
    return [Finding(
        criterion="parameter_accuracy", check="source.shaking_ignored", severity="warning",
        source="accounting", location=Location(step=index, line=line),
        message=f"the text says the plate is shaken, but step [{index + 1}] is a static "
                "incubation",
        fix="give the shaking speed in the sentence, e.g. 'incubate 2 h at room temperature "
            "on a shaker at 500 rpm'")]


def hand_quantity(said: str, shown: str, quote: str, line: int,
                  own: list[tuple[int, Any]]) -> Finding | None:
    """The warning for a quantity (``said`` as the text writes it, ``shown`` for the
    message) of the sentence ``quote`` that no step's value takes but the instruction of
    a hand step of ``own`` holds; None where no hand step holds it."""
    words = said.strip().lower()
    hands = [(i, s) for i, s in own if isinstance(s, HandStep)
             and words and words in s.instruction.lower()]
    if not hands:
        return None
    index, _ = hands[0]
    return Finding(
        criterion="completeness", check="source.unused_quantity", severity="warning",
        source="accounting", location=Location(step=index, line=line),
        message=f"'{shown}' in '{quote}' became part of the hand pause of step "
                f"[{index + 1}]: the person reads it there, the robot waits for them and "
                "does not time or measure it",
        fix="if the robot should do it (wait, shake, add), write that as a step of its own "
            "(e.g. 'Wait 2 min'); a time or amount for the person needs nothing")
