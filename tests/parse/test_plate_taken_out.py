""""Remove the plate and read it" takes the plate itself off the deck
(plateflow/parse/read_liquid_out.py): no liquid leaves its wells, so no remove step; what
the plate holds ("the medium from the plate", "the plate contents") still is emptied."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

RUN = "Robot run\n\n1. Add 50 µL of substrate to all wells.\n2. {step}\n"


def ops(step: str) -> list[str]:
    return [s.op for s in parse_protocol(RUN.format(step=step)).instrument]


@pytest.mark.parametrize("step", [
    "End of the run. Remove the plate and read the absorbance at 450 nm.",
    "Remove the assay plate, then read at 405 nm.",
    "Finally remove the black plate and read it at 450 nm.",
])
def test_taking_the_plate_out_is_no_remove(step):
    assert ops(step) == ["dispense", "read"]


@pytest.mark.parametrize("step", [
    "Remove the substrate from the plate, then read at 450 nm.",
    "Remove the plate contents, then read at 450 nm.",
    "Remove the liquid from all wells and read at 450 nm.",
])
def test_emptying_what_the_plate_holds_is_still_a_remove(step):
    assert ops(step) == ["dispense", "remove", "read"]
