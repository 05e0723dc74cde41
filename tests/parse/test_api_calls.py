"""A robot's delay call in a protocol's text is the wait it makes; offsets stay valid.
Lines written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.api_calls import calls_as_words


@pytest.mark.parametrize("line, seconds", [
    ("# Step 5: protocol.delay(minutes=5) - plate stays on deck, room temperature", 300),
    ("ctx.delay(seconds=30)", 30),
    ("Wait: protocol.delay(minutes=10, msg='let the colour develop')", 600),
    ("robot.delay(minutes=1, seconds=30)", 90),
])
def test_a_delay_call_is_a_wait(line: str, seconds: int) -> None:
    text = f"Run\n1. Add 50 uL of TMB to each well.\n2. {line}\n3. Read at 450 nm.\n"
    waits = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert [w.duration_s for w in waits] == [seconds]


@pytest.mark.parametrize("text", [
    "protocol.delay(minutes=5) then read", "no call here", "protocol.delay() with no time",
    "a.delay(seconds=2)\nb.delay(minutes=3)",
])
def test_the_rewrite_keeps_every_offset(text: str) -> None:
    assert len(calls_as_words(text)) == len(text)
    assert calls_as_words(text).count("\n") == text.count("\n")


BLOCK = """# ==========================================
# bradford_half_plate.py - OT-2 run
# ==========================================
# DECK
#   slot 1  assay plate; slot 4  12-well reservoir
# RUN
# Step 1: distribute 10 uL of each standard and sample
#         to columns 1-6 (p20 multi, new tips)
# Step 2: distribute 200 uL of dye reagent
#         to columns 1-6, mix 3x
# Step 3: {wait}
# Step 4: read absorbance at 595 nm
"""


@pytest.mark.parametrize("wait, seconds", [
    ("protocol.delay(minutes=5) - the plate stays on the deck", 300),
    ("ctx.delay(minutes=10)", 600),
    ("wait 5 min at room temperature", 300),
])
def test_a_scripts_comment_block_reads_its_wrapped_lines(wait: str, seconds: int) -> None:
    steps = parse_protocol(BLOCK.format(wait=wait)).instrument
    assert [s.op for s in steps] == ["dispense", "dispense", "incubate", "read"]
    assert all(len(s.target) == 48 for s in steps[:2])  # the wrapped "to columns 1-6"
    assert steps[2].duration_s == seconds
