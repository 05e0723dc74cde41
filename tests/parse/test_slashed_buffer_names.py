"""A buffer named by two uses joined with a slash ("Blocking/assay buffer: 1 % BSA",
"Washing/dilution buffer: PBS-T") is a liquid's definition, as "Blocking buffer: ..." is:
the action noun before the slash names the buffer, it is no blocking or washing step."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep, WashStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("definition", [
    "Blocking/assay buffer: 1 % (w/v) BSA in PBS.",
    "Washing/dilution buffer: PBS with 0.05 % Tween-20.",
    "Coating/capture buffer: 50 mM carbonate, pH 9.6.",
])
def test_a_slashed_buffer_name_is_no_step(definition):
    text = (f"Reagents:\n- {definition}\n\n1. Add 100 uL of coating solution to each well.\n"
            "2. Read at 450 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, ReadStep]


@pytest.mark.parametrize("line, kind", [
    ("Washing/rinsing: 3 x 300 uL PBS per well.", WashStep),
    ("Blocking: 200 uL of 1 % BSA per well, 1 h.", DispenseStep),
])
def test_an_action_noun_over_its_quantities_is_still_a_step(line, kind):
    text = f"1. Add 100 uL of coating solution to each well.\n2. {line}\n3. Read at 450 nm.\n"
    assert kind in [type(s) for s in parse_protocol(text).instrument[1:-1]]
