"""Sentence cues that change the plan of a step already read from the sentence.

One hook for the sentence reader: the incubator an incubation needs
(:mod:`plateflow.parse.atmosphere`), the time limit of a read
(:mod:`plateflow.parse.time_limit`) and the reader's shake before it
(:mod:`plateflow.parse.read_shake`).
"""

from __future__ import annotations

from plateflow.parse.atmosphere import atmosphere_of_the_sentence
from plateflow.parse.context import ParseContext
from plateflow.parse.read_shake import shake_before_the_read
from plateflow.parse.time_limit import time_limit_of_the_sentence


def plan_cues_of_the_sentence(ctx: ParseContext, text: str, start: int) -> None:
    """Apply every plan cue of the sentence at ``start`` to the steps read from it."""
    atmosphere_of_the_sentence(ctx, text, start)
    time_limit_of_the_sentence(ctx, text, start)
    shake_before_the_read(ctx, text, start)  # "5 s shake before the first reading"
