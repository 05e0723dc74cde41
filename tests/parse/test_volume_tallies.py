"""A tally of what a reservoir must hold ("conjugate 96 x 50 µL -> 5 mL") is a calculation
(plateflow/parse/calculations.py, ``_TALLY``): listed for the reader, never a dispense."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.calculations import is_calculation

RUN = ("Robot run\n\n1. Add 50 µL of conjugate to all wells.\n2. Read absorbance at 450 nm.\n\n"
       "{tally}\n")


@pytest.mark.parametrize("tally", [
    "Reagent totals: conjugate 96 x 50 µL -> 5 mL; stop solution 96 x 50 µL -> 5 mL.",
    "How much to pour: tracer 88 × 25 µl → 2.5 ml in trough 3.",
    "Trough check: wash buffer 48 x 100 µL => 4.8 mL plus dead volume.",
])
def test_a_volume_tally_is_no_step(tally):
    protocol = parse_protocol(RUN.format(tally=tally))
    assert [s.op for s in protocol.instrument] == ["dispense", "read"]
    assert any("x" in m.text or "×" in m.text for m in protocol.manual)


@pytest.mark.parametrize("text", [
    "substrate 208 x 20 µL -> 5.5 mL in A3",
    "detection mix 40 × 10 µl, 0.5 ml in the tube",
    "diluent 16 x 75 µL = 1.2 mL",
])
def test_a_count_times_a_volume_to_a_total_is_a_calculation(text):
    assert is_calculation(text)


@pytest.mark.parametrize("text", [
    "wash 3 x 300 µL, 5 min soak",  # a wash count: no total
    "Add 2 x 50 µL -> 100 µL per well",  # an instruction opens with its verb
    "3 x 300 µL wash buffer",
])
def test_a_count_without_a_total_is_no_calculation(text):
    assert not is_calculation(text)
