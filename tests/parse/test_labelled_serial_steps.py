"""A serial dilution under a long label ("8-ch serial dilution across the plate: take ...",
"Serial dilution, row A: ...") is read as its instruction (plateflow/parse/read_patterns.py,
``_LABEL``), and its chain carried on "down to G1" reaches that well
(plateflow/parse/serial_dilution.py, ``ONWARD``)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import TransferStep
from plateflow.parse import parse_protocol

PLATE = ("Robot run\n\n1. Add 50 µL of diluent to wells B1-H2.\n"
         "2. Add 100 µL of top standard to wells A1-A2.\n3. {step}\n"
         "4. Read absorbance at 405 nm.\n")


def transfer(step: str) -> TransferStep:
    steps = parse_protocol(PLATE.format(step=step)).instrument
    assert [s.op for s in steps] == ["dispense", "dispense", "transfer", "read"]
    return steps[2]


@pytest.mark.parametrize("step", [
    "8-ch serial dilution down the plate: take 50 µL from row A into row B, mix 4 times, "
    "and so on down to row G.",
    "12-channel dilution across the rows: take 50 µL from row A into row B and mix, and so "
    "on down to row G.",
    "Twofold series, column 1: take 50 µL from row A into row B, mix, and so on to row G.",
])
def test_a_labelled_pick_up_between_rows_is_one_chained_transfer(step):
    assert transfer(step).targets[-1][0] == "G"


@pytest.mark.parametrize("step", [
    "The robot transfers 50 µL from A1 to B1 and mixes 3 times, then B1 to C1, and so on "
    "down to G1.",
    "Transfer 50 µL from A1 to B1, mix, then B1 to C1, and so on until G1.",
    "Serial dilution, column 1: the P20 transfers 50 µL from A1 to B1 and mixes, then B1 to "
    "C1, and so on down to G1.",
])
def test_a_chain_carried_on_to_a_well_ends_there(step):
    step_ = transfer(step)
    assert step_.sources[0] == "A1" and step_.targets == ["B1", "C1", "D1", "E1", "F1", "G1"]
