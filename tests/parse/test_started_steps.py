"""A step said as its start after another clause ("..., then the reader starts the read at
405 nm") is cut off and read; it is no part of the clause before it.  Lines written for
these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import ReadStep, ShakeStep
from plateflow.parse import parse_protocol
from plateflow.parse.clauses import split_clauses
from plateflow.parse.started_steps import starts_a_step


@pytest.mark.parametrize("line, nm", [
    ("Shake 10 s at 500 rpm, then the reader starts the read at 405 nm.", 405),
    ("shake 5 s (linear), then start the kinetic read: 490 nm, every 20 s for 5 min.", 490),
    ("Mix 30 s on the orbital shaker; then the software begins the kinetic read at 570 nm.",
     570),
])
def test_the_started_read_follows_the_shake(line: str, nm: int) -> None:
    steps = parse_protocol(f"1. Add 50 uL substrate to each well.\n2. {line}\n").instrument
    assert isinstance(steps[1], ShakeStep)
    assert isinstance(steps[2], ReadStep) and steps[2].wavelength_nm == nm


@pytest.mark.parametrize("rest, started", [
    ("then the script starts the kinetic read: 460 nm", True),
    ("begin the readings at once", True),
    ("start the timer", False),  # no step noun: the wait after it says the step
    ("the reading starts at 405 nm", False),  # the noun first: no starting verb
])
def test_which_pieces_start_a_step(rest: str, started: bool) -> None:
    assert starts_a_step(rest) is started


def test_the_cut_leaves_the_shake_whole() -> None:
    pieces = split_clauses("Shake 5 s at 600 rpm, then the reader begins the read at 450 nm.")
    assert pieces == ["Shake 5 s at 600 rpm", "the reader begins the read at 450 nm."]
