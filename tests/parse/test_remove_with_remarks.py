"""An emptying followed by remarks on how to do it is an emptying: the tips of "tips against
the wall" are not what is removed (issue 13: blind set m), while "remove the tips" or
"discard the unused strips" stay bench work; misspelt "supernatent" reads as its word."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol


def _ops(line: str) -> list[str]:
    text = ("Protocol\n1. Add 100 µL of cells to each well.\n2. Incubate 2 h at 37 °C.\n"
            f"3. {line}\n4. Add 100 µL of DMSO to each well.\n5. Read at 570 nm.\n")
    return [step.op for step in parse_protocol(text).instrument]


@pytest.mark.parametrize("line", [
    "Remove the medium with a multichannel, tips against the wall, leave about 20 µl.",
    "Aspirate the culture medium gently, tips angled to the side of the wells.",
    "remove supernatent very carefuly, pipette tips at the edge, leave ~10 µl behind",
])
def test_a_removal_with_a_remark_on_tips_empties_the_wells(line):
    assert _ops(line) == ["dispense", "incubate", "remove", "dispense", "read"]


@pytest.mark.parametrize("line", [
    "Remove the tips from the multichannel.",
    "Remove the unused strips, return them to the bag.",
])
def test_removing_tips_or_strips_is_no_plate_step(line):
    assert "remove" not in _ops(line)
