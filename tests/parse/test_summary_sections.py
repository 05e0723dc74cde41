"""A description above a procedure list is its summary, not a second run (issue 13)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.parse import parse_protocol

PROCEDURE = ("## Procedure\n1. Robot washes the plate 3 times with 250 µL wash buffer.\n"
             "2. Robot adds 100 µL of detection antibody to each well.\n"
             "3. Robot adds 100 µL of substrate to each well.\n")


def _ops(text: str) -> list[str]:
    return [s.op for s in parse_protocol(text).instrument]


@pytest.mark.parametrize("summary", [
    "## Description\nThe plate is washed 3 times with 250 µL wash buffer, then 100 µL antibody "
    "is added to each well and the robot adds 100 µL substrate.\n\n",
    "## Overview\nThe robot will wash the plate three times and add 100 µL of detection "
    "antibody and 100 µL of substrate to each well.\n\nLinks:\n* part 1\n\n",
    "## About this protocol\nIn this run the OT-2 washes the plate, dispenses 100 µL of "
    "antibody into each well, then dispenses the substrate.\n\n",
])
def test_a_summary_above_the_procedure_adds_no_steps(summary):
    assert _ops(f"# Robot ELISA part 3\n\n{summary}{PROCEDURE}") == ["wash", "dispense",
                                                                       "dispense"]


def test_a_description_without_a_later_procedure_is_the_protocol():
    text = ("# Dye check\n\n## Description\nAdd 100 µL of dye to each well. Read the plate at "
            "450 nm.\n")
    assert _ops(text) == ["dispense", "read"]


def test_a_preparation_section_between_summary_and_procedure_stays_manual():
    text = ("# Run\n\n## Description\nThe robot adds substrate.\n\n### Preparation\n"
            "Dilute the antibody 1:1000 in a 15 mL tube.\n\n" + PROCEDURE)
    protocol = parse_protocol(text)
    assert [type(s) for s in protocol.instrument] == [WashStep, DispenseStep, DispenseStep]
    assert any("1:1000" in m.text for m in protocol.manual)
