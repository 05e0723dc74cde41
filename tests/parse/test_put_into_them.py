"""A volume put "in them" / "into those" during plate work goes into the wells the sentence
named before (read_liquids._INTO_THEM): a dispense, not bench work."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

START = "Add 100 µL of cells to the inner wells of a 96-well plate.\n"


@pytest.mark.parametrize("line, liquid", [
    ("Leave the outer wells empty of cells - just put 100 uL plain medium in them.", "medium"),
    ("For the blanks, take the wells of column 12 and put 100 µL of buffer into those.", "buffer"),
    ("The edge wells get no cells; put 150 µL PBS in these to limit evaporation.", "PBS"),
])
def test_a_volume_put_in_them_is_a_dispense(line, liquid):
    steps = parse_protocol(START + line + "\nIncubate overnight at 37 °C.\n").instrument
    assert [s.op for s in steps] == ["dispense", "dispense", "incubate"]
    assert liquid in steps[1].reagent


def test_put_into_them_as_tubes_stays_bench_work():
    text = START + "Label two tubes and put 500 µL of buffer into them.\n"
    found = parse_protocol(text)
    assert [s.op for s in found.instrument] == ["dispense"]
    assert any("tubes" in m.text for m in found.manual)
