"""A step label may open with a factor or an ordinal ("3-fold dilution down: take ...",
"2nd antibody: add ..."; read_patterns._LABEL), and a serial dilution from a line whose wells
hold only the diluent in part carries on from the wells that hold something else
(serial_dilution.restrict_to_filled)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, TransferStep
from plateflow.parse import parse_protocol

FILLED = ("1. Add 50 µL of diluent to columns 2-10 of rows A-D.\n"
          "2. Add 50 µL of diluent to wells E1-E10 (diluent control).\n"
          "3. Add 100 µL of antiserum to column 1, rows A-D.\n")


def transfer(text: str) -> TransferStep:
    found = [s for s in parse_protocol(text).instrument if isinstance(s, TransferStep)]
    assert len(found) == 1
    return found[0]


@pytest.mark.parametrize("label", [
    "2-fold dilution along the rows", "3x dilution series", "Two-fold series",
])
def test_a_numbered_label_before_the_instruction(label):
    text = FILLED + (f"4. {label}: take 50 µL from column 1 into column 2, mix, and so on up "
                     "to column 10.\n5. Read at 450 nm.\n")
    step = transfer(text)
    assert step.volume_ul == 50
    assert sorted({w[0] for w in step.sources}) == ["A", "B", "C", "D"]


def test_an_ordinal_label_names_the_step():
    text = ("Add 100 µL of sample to each well of the plate.\n"
            "2nd antibody: add 100 µL of anti-rabbit HRP to each well.\nRead at 450 nm.\n")
    steps = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert [s.volume_ul for s in steps] == [100, 100]
    assert "anti-rabbit" in steps[1].reagent.lower()


@pytest.mark.parametrize("move", [
    "Transfer 50 µL from column 1 to column 2, mix, and continue to column 10.",
    "Move 50 µL from column 1 into column 2, mix, and so on up to column 10.",
])
def test_diluent_only_wells_of_the_first_line_carry_nothing(move):
    step = transfer(FILLED + f"4. {move}\n5. Read at 450 nm.\n")
    assert {w for w in step.sources if w.endswith("1") and len(w) == 2} == \
        {"A1", "B1", "C1", "D1"}
    assert not any(w.startswith("E") for w in step.sources + step.targets)


def test_sources_of_two_liquids_both_carry():
    text = ("Put 50 µL of diluent into rows B-G.\nPut 100 µL of standard into A1-A6.\n"
            "Put 100 µL of sample into A7-A12.\n"
            "Transfer 50 µL from row A to row B, mix, and continue to row G.\nRead at 450 nm.\n")
    step = transfer(text)
    assert {w for w in step.sources if w[0] == "A"} == {f"A{i}" for i in range(1, 13)}
