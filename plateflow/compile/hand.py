"""A step a person does to the plate mid-run (tier 4): the robot pauses and asks for it.

"Invert the plate and blot it on paper towels", "tap the plate dry", "centrifuge the plate
briefly", "remove the seal": no module of a liquid handler does these, and a robot engineer
does not drop them or fold them into a wash without a word (residual wash buffer dilutes the
next reagent; a spin brings drops down before a read).  The parser keeps such a sentence as
a :class:`~plateflow.model.protocol.HandStep` in its place; here it becomes one PAUSE whose
message names the step and says what to do, so the run stops, the person does it and
resumes.  The plate stays where it is (the person takes it and puts it back); the exports
turn the PAUSE into the robot's own pause (opening a Heater-Shaker's latch around it).
"""

from __future__ import annotations

from plateflow.compile import rules
from plateflow.compile.context import CompileContext
from plateflow.model.commands import Pause
from plateflow.model.protocol import HandStep, RemoveStep

HAND_PREFIX = "By hand"
"""How a hand step's PAUSE message starts (the exports count such stops by it)."""


EMPTY_NOTE = ("The wells are empty and the robot refills them as soon as you continue: do "
              "it at once, do not leave the plate standing.")
"""What a hand step between emptying the wells and their next addition adds to its pause
(invert and blot after a wash): the wells stand dry as long as the person takes, which the
plan's longest empty-well time cannot count (simulate/summary.py names these pauses)."""
_LIQUID = frozenset({"dispense", "transfer", "remove", "wash"})
"""Step kinds that change what the wells hold (a lid, shake, read, wait or other hand step
leaves them as they were, so the search for the steps around a pause passes over them)."""
_FILLS = frozenset({"dispense", "wash", "transfer"})


def hand_message(step_number: int, instruction: str, empty: bool = False) -> str:
    """``By hand (step 5): Invert the plate and blot it ... Put the plate back where it was,
    then continue`` for the 1-based ``step_number``; with ``empty`` the wells stand empty
    until the next addition, and the message says so (:data:`EMPTY_NOTE`)."""
    text = instruction.strip().rstrip(".;,")
    text = text[:1].upper() + text[1:]
    note = f"{EMPTY_NOTE} " if empty else ""
    # (", then continue" closes every pause request: the exports join requests by it)
    return f"{HAND_PREFIX} (step {step_number}): {text}. {note}Put the plate back where it " \
        "was, then continue"


def hand(ctx: CompileContext, step: HandStep) -> None:
    """One PAUSE at the step's place asking the person for ``step.instruction``."""
    ctx.emit(Pause, rules.HAND, message=hand_message(ctx.step + 1, step.instruction,
                                                     _on_empty_wells(ctx)))


def _on_empty_wells(ctx: CompileContext) -> bool:
    """Whether the current (hand) step stands between the emptying of the wells (a wash, or
    a removal of all they hold) and their next addition."""
    steps = ctx.protocol.instrument
    before = next((s for s in reversed(steps[:ctx.step]) if s.op in _LIQUID), None)
    after = next((s for s in steps[ctx.step + 1:] if s.op in _LIQUID), None)
    emptied = before is not None and (before.op == "wash" or (
        isinstance(before, RemoveStep) and before.volume_ul is None))
    return emptied and after is not None and after.op in _FILLS
