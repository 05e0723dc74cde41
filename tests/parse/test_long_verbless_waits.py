"""A verbless clause that names its wait by a treatment's noun ("Drug exposure, 37 °C, 72 h",
"Treatment: 96 h") waits up to a week; another verbless time over two days ("stable for 3
days") is still no wait."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("line, seconds", [
    ("Drug exposure, 37 °C, 5 % CO2, 72 h", 259200),
    ("Treatment: 96 h at 37 °C", 345600),
    ("Compound stimulation, 37 °C, 60 h", 216000),
])
def test_a_named_treatment_waits_more_than_two_days(line, seconds):
    text = f"- Add 10 uL of drug to each well\n- {line}\n- Read luminescence\n"
    waits = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert [resolve(s.duration_s) for s in waits] == [seconds]


@pytest.mark.parametrize("line", [
    "The colour is stable for 3 days.", "Signal stable for 72 h at 4 °C.",
    "Keep the reagent 1 week at 4 °C."])
def test_other_long_times_stay_no_wait(line):
    text = f"- Add 10 uL of drug to each well\n- {line}\n- Read luminescence\n"
    assert not [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
