"""A fill whose object is the plate (issue 13): "Fill a black 96-well plate with 150 µL of X
per well" adds X; the plate is where it goes, no part of the liquid's name."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench


@pytest.mark.parametrize("sentence, liquid, volume", [
    ("Fill a black 96-well plate with 150 ul 4 uM calcein-AM per well.", "4 uM calcein-AM", 150),
    ("Fill the plate with 200 ul PBS.", "PBS", 200),
    ("Fill each new microplate with 80 µl of assay buffer.", "assay buffer", 80),
])
def test_the_liquid_of_a_plate_fill_follows_with(sentence: str, liquid: str,
                                                   volume: float) -> None:
    text = f"Assay\n\n1. Add 50 ul sample to each well.\n2. {sentence}\n3. Read at 450 nm.\n"
    ops = to_bench(parse_protocol(text))["instrument"]
    assert [s["op"] for s in ops] == ["dispense", "dispense", "read"]
    assert ops[1]["reagent"] == liquid and ops[1]["volume_ul"] == volume
