"""A "Note" or "WARNING" heading covers its own paragraph, and protocols.io numbers its
steps as "7 Wash ..." (a number, one space, the verb): the steps after an aside are read."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

BEFORE = """Procedure
1 Add 100 µL of standard or sample to each well.
2 Incubate 1 h at 37 °C.
"""
AFTER = """
3 Wash the plate 3 times with 300 µL of wash buffer.
4 Add 100 µL of TMB substrate to each well.
5 Read the absorbance at 450 nm.
"""


@pytest.mark.parametrize("aside", [
    "WARNING\nThe stop solution is corrosive: wear gloves.\n",
    "Note\nThe plate can stand with wash buffer for up to 10 min.\n",
    "CAUTION:\nDo not let the wells dry out between the steps.\n",
])
def test_steps_after_an_aside_heading_are_read(aside):
    ops = [s.op for s in parse_protocol(BEFORE + "\n" + aside + AFTER).instrument]
    assert ops == ["dispense", "incubate", "wash", "dispense", "read"]


@pytest.mark.parametrize("numbered", [
    "1 Add 100 µL of sample to each well.\n2 Incubate 1 h at 37 °C.\n3 Read at 450 nm.\n",
    "1 Pipette 100 µL of sample into each well.\n2 Incubate 1 h at 37 °C.\n"
    "3 Read the absorbance at 450 nm.\n",
    "10 Dispense 100 µL of sample into each well.\n11 Incubate 1 h at 37 °C.\n"
    "12 Measure the absorbance at 450 nm.\n",
])
def test_a_bare_step_number_before_a_verb_is_a_list_mark(numbered):
    ops = [s.op for s in parse_protocol("Procedure\n" + numbered).instrument]
    assert ops == ["dispense", "incubate", "read"]


def test_a_number_before_a_quantity_stays_in_its_sentence():
    # "37 C" and "2 Hours" after a wrapped line are no step numbers: no verb follows them
    text = ("Procedure\n1. Add 100 µL of sample to each well and incubate at\n37 C for 2 "
            "hours.\n2. Read the absorbance at 450 nm.\n")
    steps = parse_protocol(text).instrument
    incubation = next(s for s in steps if s.op == "incubate")
    assert incubation.temperature_c == 37
