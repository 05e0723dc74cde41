"""A short title at the margin over indented lines heads them (plateflow/parse/lines.py,
``_heads_indented_block``): a deck or labware block ("Equipment on the deck" / "  Slot 2:
...") ends at the next such title, so the steps under "Things the OT-2 must do" are read
and are not swallowed by the labware section above them."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.lines import _is_heading_like
from plateflow.parse.segment import segment

DECK = ("Robot run for a kinase assay\n\n"
        "{deck}\n"
        "  Slot 4: black 96-well plate\n"
        "  Slot 7: 12-well reservoir, A1 = kinase buffer\n\n"
        "{layout}\n"
        "  rows A-D: compound K-7      rows E-H: vehicle\n\n"
        "{steps}\n"
        "  1. The robot adds 40 µL of kinase buffer to all wells.\n"  # (an imperative is
        "  2. It then waits 20 min at room temperature.\n"  # read under any heading, these
        "  3. You read luminescence.\n")  # only under one of steps)


@pytest.mark.parametrize("deck, layout, steps", [
    ("Equipment on the deck", "Plate layout (columns 1-12 used)", "Things the robot should do"),
    ("Deck layout / labware", "Where things go on the plate", "What the pipettor has to do"),
    ("Labware and modules", "Map of the wells (8 rows, 12 columns)",
     "Steps for the liquid handler here"),
])
def test_steps_below_a_deck_block_are_read(deck, layout, steps):
    protocol = parse_protocol(DECK.format(deck=deck, layout=layout, steps=steps))
    assert [s.op for s in protocol.instrument] == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("line, below", [
    ("Plate map of the run (columns 1-12, rows A-H)", "  rows A-D: standards"),
    ("Steps the pipettor should carry out", " 1. Add 10 µL buffer."),
    ("Deck / labware", "    Slot 1: plate"),
])
def test_a_margin_title_over_indented_lines_is_a_heading(line, below):
    assert _is_heading_like(line, below)


@pytest.mark.parametrize("line, below", [
    ("Add the buffer to every well of", "    the plate"),  # an instruction wraps
    ("Steps the pipettor should carry out", "1. Add 10 µL buffer."),  # not indented: as before
    ("The plate was read at 450 nm after the", "   stop solution"),
])
def test_a_line_that_is_no_title_stays_text(line, below):
    assert not _is_heading_like(line, below)


def test_the_layout_block_gets_its_own_heading():
    text = DECK.format(deck="Deck", layout="Layout of the wells (all 8 rows)",
                       steps="Robot steps")
    headings = [h for _, h in segment(text).headings]
    assert "Layout of the wells (all 8 rows)" in headings
