"""Work in a cell-culture plate (6, 12, 24 or 48 wells) is bench work, not an assay step.

"Add 200 µL lysis buffer per well of the 24-well culture plate" was a 200 µL dispense into
every well of the assay plate; plateflow's plates are 96, 384 and 1536 wells, and the
culture formats are ``culture_formats`` in ``lexicon/plates.yaml``.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.culture_plates import names_culture_plate

_TEXT = "1. {}\n2. Add 100 µL of TMB to each well of the assay plate.\n3. Read at 450 nm.\n"


@pytest.mark.parametrize("sentence", [
    "Add 200 µL lysis buffer per well of the 24-well culture plate.",
    "Seed 500 µL of cells into each well of a 12-well plate.",
    "Add 1 mL of medium to each well of the 6-well dish.",
    "Pipette 300 µl of fixative into the wells of the 48 well tissue culture plate.",
])
def test_a_culture_plate_dispense_is_manual(sentence):
    protocol = parse_protocol(_TEXT.format(sentence))
    assert [s.op for s in protocol.instrument] == ["dispense", "read"]
    assert any(sentence[:20] in m.text for m in protocol.manual)


@pytest.mark.parametrize("text", [
    "Add 200 µL of buffer to each well of the 96-well plate.",
    "Add 50 µL from the 12-well reservoir to each well.",
    "Dispense 25 µL into a 384-well plate.",
])
def test_assay_plates_and_reservoirs_are_no_culture_plate(text):
    assert not names_culture_plate(text)
