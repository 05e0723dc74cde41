"""A plate-wait verb with no object, straight followed by the bench ("equilibrate on bench,
RT, 15 min", "cool on the lab bench, 10 min"): the plate waits there, as after "to room
temperature" or "in the incubator"."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("line, seconds", [
    ("Take the plates out of the incubator, equilibrate on bench, RT, 15 min", 900),
    ("Equilibrate on the bench for 20 min.", 1200),
    ("Then cool on the lab bench, 10 min.", 600),
])
def test_a_wait_on_the_bench_is_an_incubation(line, seconds):
    text = ("- Add 10 uL of drug to each well.\n- Incubate 6 h at 37 °C.\n"
            f"- {line}\n- Read luminescence.\n")
    waits = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert [resolve(s.duration_s) for s in waits] == [21600, seconds]


def test_a_liquid_brought_to_the_bench_is_still_no_wait():
    text = ("- Equilibrate the detection reagent on the bench for 30 min.\n"
            "- Add 10 uL of drug to each well.\n- Read luminescence.\n")
    assert not [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
