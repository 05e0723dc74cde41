"""An aspiration "from Pos 3" (a numbered deck position, as a liquid handler's method names
its source plate or trough) loads the head for the dispense after it: no emptying of the
assay plate's wells (read_patterns._PICKUP)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

START = "Add 20 µL of cells to all wells of the assay plate.\nIncubate 16 h at 37 °C.\n"


@pytest.mark.parametrize("line", [
    "Aspirate 5 uL from Pos 3, dispense 5 uL into the assay plate.",
    "Then aspirate 10 µL from deck Pos 2 and dispense 10 µL into all wells of the assay plate.",
    "Head: aspirate 2 uL from Pos 12, dispense 2 uL into the assay plate, no mix.",
])
def test_an_aspiration_from_a_deck_position_is_no_removal(line):
    ops = [s.op for s in parse_protocol(START + line + "\nRead luminescence.\n").instrument]
    assert ops == ["dispense", "incubate", "dispense", "read"]


def test_an_aspiration_from_the_wells_still_empties_them():
    text = START + "Aspirate 10 µL from each well.\nRead luminescence.\n"
    ops = [s.op for s in parse_protocol(text).instrument]
    assert "remove" in ops
