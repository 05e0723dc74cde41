"""A wash said again by reference ("wash as in step 3", "as before", "again as above") is
the whole wash it names, its tap or blot at the end included (review25: the second wash of
a kit went straight to the substrate without the tap the kit's step 8.3 ends with)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import HandStep, WashStep
from plateflow.parse import parse_protocol

_TEXT = ("ELISA\n\n1. Add 100 uL sample to each well.\n2. Incubate 30 min.\n"
         "3. Wash 3 times with 300 uL wash buffer{tap}\n4. Add 100 uL conjugate to each well.\n"
         "5. Incubate 30 min.\n6. {again}\n7. Add 100 uL TMB to each well.\n8. Read at 450 nm.\n")


@pytest.mark.parametrize("tap", [
    ". After the last wash, tap the plate dry on paper towels.",
    ", then blot the plate on paper towels.",
    "; then invert the plate and tap it firmly on absorbent paper.",
])
@pytest.mark.parametrize("again", ["Wash as in step 3.", "Wash the plate again as above.",
                                   "Wash as before."])
def test_a_wash_said_again_keeps_its_tap(tap, again):
    steps = parse_protocol(_TEXT.format(tap=tap, again=again)).instrument
    ops = [s.op for s in steps]
    assert ops == ["dispense", "incubate", "wash", "hand", "dispense", "incubate", "wash",
                   "hand", "dispense", "read"]
    assert isinstance(steps[6], WashStep) and steps[6].repeats == 3
    assert isinstance(steps[7], HandStep) and steps[7].span.line == 8  # the line that says it


def test_a_wash_of_its_own_has_no_tap_of_another():
    steps = parse_protocol(_TEXT.format(tap=". Tap the plate dry.",
                                        again="Wash 4 times with 300 uL.")).instrument
    assert [s.op for s in steps].count("hand") == 1
