"""A dispense verb with only the tip's technique after it ("dispense without touching the
liquid", "dispense slowly at the top of the well"; ``tip_positions`` of
lexicon/no_step_phrases.yaml) tells how the addition already written is done: no step."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.no_step_clauses import only_manner

RUN = "Robot run\n\n1. Add 10 µL of buffer to column 3. {remark}\n2. Read at 450 nm.\n"


@pytest.mark.parametrize("remark", [
    "Dispense without touching the liquid.",
    "Fresh tips per column; dispense slowly at the top of the well.",
    "Pipette above the meniscus, then touch off.",
    "New tip each time, dispense contact-free.",
])
def test_a_technique_remark_is_no_dispense(remark):
    steps = parse_protocol(RUN.format(remark=remark)).instrument
    assert [s.op for s in steps] == ["dispense", "read"]
    assert steps[0].reagent == "buffer"


@pytest.mark.parametrize("obj, manner", [
    (" without touching the liquid", True),
    (" gently at the top of the well", True),
    (" 10 µL of buffer at the top of the well", False),  # a liquid: a step
    (" the substrate without touching the liquid", False),
])
def test_only_a_technique_is_no_object(obj, manner):
    assert only_manner(obj) is manner
