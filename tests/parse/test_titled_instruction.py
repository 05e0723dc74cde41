"""A protocol written on one line after its name ("Protein assay: add 20 µL of sample to each
well, then 200 µL of dye; read at 595 nm") is read, not taken whole as the kit's title (its
steps were lost: 'no protocol steps found'); a plain first line stays the title (issue 13:
line structure)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("text, volumes", [
    ("Protein assay: add 20 µL of sample to each well, then 200 µL of dye; read at 595 nm.",
     [20, 200]),
    ("Bradford micro-assay: pipette 10 µL standard per well and add 200 µL dye reagent.",
     [10, 200]),
    ("Quick MTT: add 10 uL MTT to each well, incubate 3 h at 37 C, read at 570 nm.", [10]),
])
def test_a_one_line_protocol_after_its_name_is_read(text, volumes):
    steps = parse_protocol(text + "\n").instrument
    assert [s.volume_ul for s in steps if isinstance(s, DispenseStep)] == volumes


def test_a_name_line_before_the_steps_stays_the_title():
    protocol = parse_protocol("IL-6 ELISA: instructions for use\n\n1. Add 100 µL of sample to "
                              "each well.\n2. Read at 450 nm.\n")
    assert protocol.kit_title.startswith("IL-6 ELISA")
    assert len(protocol.instrument) == 2
