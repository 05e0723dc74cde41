"""Amounts made up for the plate are no additions (issue 13: blind set m): what one plate or
run needs ("Per plate 12 mL = 60 µL enzyme + 11.94 mL buffer", "for 2 plates 24 mL") and a
make-up written as a sum are preparation; a per-well amount after "for each plate" is not."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

_PROCEDURE = ("\n\nProcedure\n1. Add 50 µL of sample to each well.\n"
              "2. Add 50 µL of detection mix to every well.\n3. Read at 535 nm.\n")


def _dispenses(preparation: str) -> list[float | None]:
    steps = parse_protocol(f"Detection mix\n{preparation}{_PROCEDURE}").instrument
    return [getattr(s, "volume_ul", None) for s in steps if s.op == "dispense"]


@pytest.mark.parametrize("line", [
    "Per plate 6 mL = 30 uL enzyme + 5.97 mL assay buffer",
    "One plate needs 5.5 mL = 11 µl probe + 5.489 mL buffer",
    "for 2 plates: 40 µL substrate + 11.96 mL buffer, in a foil-wrapped tube",
    "per 384-well plate 25 µl dye + 20 mL TE",
])
def test_an_amount_made_up_for_the_plate_is_no_addition(line):
    assert _dispenses(line) == [50.0, 50.0]


def test_a_per_well_amount_for_each_plate_is_an_addition():
    text = ("Procedure\n1. Add 50 µL of sample to each well.\n"
            "2. For each plate: 25 µL detection mix per well.\n3. Read at 535 nm.\n")
    steps = parse_protocol(text).instrument
    assert [getattr(s, "volume_ul", None) for s in steps if s.op == "dispense"] == [50.0, 25.0]
