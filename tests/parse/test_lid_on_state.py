""""Lid ON", "heater ON", "cover ON": the capitals say a state, not "overnight" (ON is a bench
card's overnight only on its own: "seal, ON.", "ON at 4 °C"; plateflow/parse/durations.py).
Our own phrases."""

from __future__ import annotations

import pytest

from plateflow.parse.quantities import find_durations


@pytest.mark.parametrize("text", ["plate in the reader, lid ON.", "heater: ON, 37 C",
                                  "Cover ON; go on with step 5", "shaker=ON, 300 rpm"])
def test_a_switched_state_is_no_overnight(text: str) -> None:
    assert find_durations(text) == []


@pytest.mark.parametrize("text", ["seal, ON.", "ON at 4 °C", "coat plate, ON 4C"])
def test_overnight_in_capitals_still_reads(text: str) -> None:
    found = find_durations(text)
    assert len(found) == 1 and found[0].value.min == 28800
