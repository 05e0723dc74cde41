"""A destination written before the verb, with what the wells hold or a quoted label ("To
the wells of the coloured samples add ...", 'To the wells "colour blank" add ...'), and a
liquid given 'instead' of the one before (issue 13: targets and qualifiers)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

TITLE = "Antioxidant assay\n\n1. Add 180 µL of DPPH solution to all wells.\n"


@pytest.mark.parametrize("sentence, reagent, volume", [
    ("To the wells of the coloured samples add 180 µl of methanol.", "methanol", 180),
    ('To the wells "colour blank" of each extract add instead 150 µL of ethanol.', "ethanol",
     150),
    ("Into the wells containing the highest standard add 20 µL of buffer.", "buffer", 20),
    ("In each blank well, pipette 50 µL of diluent.", "diluent", 50),
    ("To the blank wells add 180 µL of methanol instead.", "methanol", 180),
])
def test_a_fronted_destination_leaves_the_liquid_its_name(sentence, reagent, volume):
    steps = parse_protocol(TITLE + f"2. {sentence}\n3. Read at 517 nm.\n").instrument
    added = steps[1]
    assert isinstance(added, DispenseStep) and added.volume_ul == volume
    assert added.reagent.split(" (")[0] == reagent  # 'instead' is no part of the name


def test_an_italian_instead_is_read_too():
    text = ("Saggio DPPH\n\n1) Aggiungere 180 µl di soluzione DPPH in tutti i pozzetti.\n"
            "2) Nei pozzetti del bianco aggiungere invece 180 µl di metanolo.\n"
            "3) Leggere l'assorbanza a 517 nm.\n")
    steps = parse_protocol(text).instrument
    assert isinstance(steps[1], DispenseStep) and steps[1].volume_ul == 180
    assert steps[1].reagent.split(" (")[0] == "methanol"
