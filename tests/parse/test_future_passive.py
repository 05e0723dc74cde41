"""Methods written in the future passive ("50 µL of X will be added to each well"), as in a
grant proposal or a study plan, are read as the same steps in the present passive
(plateflow/parse/future_passive.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.future_passive import present_passive

START = "Samples (25 µL) will be pipetted into each well of a 96-well plate. "


def ops(text: str) -> list[str]:
    return [s.op for s in parse_protocol(text).instrument]


@pytest.mark.parametrize("text, expected", [
    (START + "Then 75 µL of the dye solution will be added to each well. The plate will then "
     "be read at 595 nm.", ["dispense", "dispense", "read"]),
    (START + "Forty microliters of working reagent will subsequently be added to every well, "
     "after which the plate will be incubated for 15 min at 37 °C.",
     ["dispense", "dispense", "incubate"]),
    (START + "Substrate (50 µL) will then be added to each well, and the plate will be "
     "shaken on an orbital shaker for 30 s. Absorbance will be measured at 562 nm.",
     ["dispense", "dispense", "shake", "read"]),
])
def test_future_passive_steps_are_read(text, expected):
    assert ops(text) == expected


def test_the_shake_keeps_its_time():
    found = parse_protocol(START + "Then 10 µL of stop mix shall be added to each well and the "
                                   "plate shall be shaken for 20 s.")
    shake = [s for s in found.instrument if s.op == "shake"]
    assert len(shake) == 1 and shake[0].duration_s == 20


@pytest.mark.parametrize("text, expected", [
    ("100 µL will then be added", "100 µL is then added"),
    ("the plate shall be shaken briefly", "the plate is shaken briefly"),
    ("the plate will be at room temperature", "the plate will be at room temperature"),
    ("samples should be added", "samples should be added"),
    ("the serum will then be diluted 1:10", "the serum will then be diluted 1:10"),
    ("We will be using a new reader", "We will be using a new reader"),
])
def test_only_a_future_passive_auxiliary_is_rewritten(text, expected):
    assert present_passive(text) == expected
