"""A sentence that says where a liquid sits on the plate, with no volume ("X goes in column 1
as the standard", "Standards go in row A"), is a statement of the layout for the person: a
MANUAL item in its words, never dropped (parse/well_states.py places_a_liquid)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

TEXT = ("Assay\n\n1. Dilute each lysate 1:50 in PBS, then put 100 µl per well.\n   {line}\n"
        "2. Incubate overnight at 4 °C.\n")


@pytest.mark.parametrize("line", [
    "Purified His-GFP (0-500 ng/ml, 2-fold, made in the same buffer) goes in column 1 as the "
    "standard.",
    "The BSA standard series goes into columns 1 and 2.",
    "Standards go in row A, samples in rows B-H.",
    "The blank belongs in H12.",
])
def test_where_a_liquid_sits_is_listed_for_the_person(line):
    protocol = parse_protocol(TEXT.format(line=line))
    assert line in [m.text for m in protocol.manual]
    assert [s.op for s in protocol.instrument] == ["dispense", "incubate"]


def test_a_liquid_that_goes_in_with_a_volume_is_still_a_step():
    protocol = parse_protocol(TEXT.format(line="Then 50 µL of conjugate goes into every well."))
    assert [s.op for s in protocol.instrument][:2] == ["dispense", "dispense"]
