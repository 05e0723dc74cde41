"""'to every well except the NSB wells, which get 25 µL assay buffer instead': both additions."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.substitutions import substitution_pieces


@pytest.mark.parametrize("sentence", [
    "Add 25 µL antiserum to every well except the NSB wells, which get 25 µL assay buffer "
    "instead.",
    "Add 25 µL of antiserum to all wells except the NSB wells; the NSB wells receive 25 µL of "
    "assay buffer instead.",
    "Pipette 25 µL antiserum into each well except the NSB wells (which get 25 µL of assay "
    "buffer instead).",
])
def test_the_excluded_wells_get_their_substitute(sentence):
    steps = parse_protocol(f"Procedure\n1. {sentence}\n2. Incubate 1 h at room temperature.\n"
                           "3. Read at 450 nm.\n").instrument
    adds = [s for s in steps if s.op == "dispense"]
    assert len(adds) == 2
    assert "antiserum" in adds[0].reagent and "assay buffer" in adds[1].reagent
    assert adds[0].volume_ul == adds[1].volume_ul == 25


@pytest.mark.parametrize("sentence", [
    "Add 100 µL to all wells except A1.",
    "Add 50 µL of buffer instead of water to every well.",
    "Add 50 µL of diluent to every well except the blanks, and mix.",
])
def test_no_substitution_no_pieces(sentence):
    assert substitution_pieces(sentence) is None
