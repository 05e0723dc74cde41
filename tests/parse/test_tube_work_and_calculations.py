"""Bench work in tubes stays manual, even beside plate words; worked calculations are no steps.

* a destination shared by two liquids ("Add 400 µL of X and 200 µL of Y to each tube");
* an instrument named after the plate ("shake on the plate shaker") says nothing of where
  the liquid is;
* "(1.5 mg/mL × 15 mL) / 900 mg/mL = 0.025 mL of stock" computes, it instructs nothing.
"""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.calculations import is_calculation
from plateflow.parse.parser import parse_protocol

_PLATE_PART = ("Add 100 µL of each extract to the wells of a 96-well plate.\n"
               "Read the absorbance at 540 nm.\n")


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("sentence", [
    "Add 300 µL of hexane and 150 µL of isopropanol to each labelled 2 mL tube.",
    "Pipette 500 µl of lysis buffer and 50 µl of proteinase K into every sample vial.",
    "Add 20 µL of reagent A, then 80 µL of reagent B to the microcentrifuge tubes.",
])
def test_a_destination_shared_by_two_liquids_keeps_both_in_the_tube(sentence: str) -> None:
    steps = _steps(f"{sentence}\n{_PLATE_PART}")
    assert [s["op"] for s in steps] == ["dispense", "read"]
    assert steps[0]["volume_ul"] == 100.0


@pytest.mark.parametrize("shake", [
    "Vortex, then shake on the plate shaker for 15 minutes.",
    "Mix the tubes on a microplate shaker for 10 min.",
    "Vortex briefly and put on the plate rotator for 30 min.",
])
def test_tube_work_on_a_plate_instrument_stays_manual(shake: str) -> None:
    text = ("Transfer 500 µL of the homogenate to a fresh 1.5 mL tube.\n"
            f"{shake}\n{_PLATE_PART}")
    steps = _steps(text)
    assert [s["op"] for s in steps] == ["dispense", "read"]


@pytest.mark.parametrize("line", [
    "(2 mg/mL * 10 mL) / 800 mg/mL = 0.025 mL of the oil stock",
    "Total volume = 96 wells x 100 µL = 9.6 mL of conjugate",
    "Stock needed: 25 µL + 475 µL diluent = 500 µL of standard 1",
])
def test_a_worked_calculation_is_no_step(line: str) -> None:
    assert is_calculation(line)
    text = f"Add 50 µL of sample to each well.\n{line}\nRead at 450 nm.\n"
    steps = _steps(text)
    assert [s["op"] for s in steps] == ["dispense", "read"]
    assert any(line[-12:] in m.text for m in parse_protocol(text).manual)  # listed, not dropped


@pytest.mark.parametrize("line", [
    "Reservoir 3 = wash buffer",
    "Add 245 µL (= 0.0245 mL) of the oil to each well.",
    "Wash x5 with PBST (more washes = lower background).",
    "S0 = 0 ng/mL, S1 = 1 ng/mL",
])
def test_a_name_or_an_instruction_with_an_equals_sign_is_no_calculation(line: str) -> None:
    assert not is_calculation(line)
