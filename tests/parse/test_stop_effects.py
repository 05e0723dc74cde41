"""A stop solution added, then in the same sentence what it does ("..., the reaction is
terminated"): one addition, not a second stop with no volume
(plateflow/parse/stop_objects.py restates_stop).  Our own sentences."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

LEAD = "Add 100 µL substrate per well. Incubate 10 min. "
TEXTS = [
    LEAD + "Add 50 µL of stop liquid to every well quickly, the reaction is terminated. Read.",
    LEAD + "Add 50 µL of 2 M H2SO4 to every well; the reaction is stopped. Read at 450 nm.",
    LEAD + "Pipette 50 µL stop reagent per well and the colour reaction is halted. Read 450 nm.",
]


@pytest.mark.parametrize("text", TEXTS)
def test_the_effect_of_a_stop_is_no_second_stop(text: str) -> None:
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert [d.volume_ul for d in dispenses] == [100, 50]


def test_a_stop_with_its_own_liquid_stays() -> None:
    text = LEAD + "Add 50 µL stop solution to plate 1 wells, then stop row H with 50 µL acid."
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert [d.volume_ul for d in dispenses] == [100, 50, 50]
