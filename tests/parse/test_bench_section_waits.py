"""A verbless line with a time or a temperature in an off-plate or preparation section is a
step of the bench work ("Boiling water bath 15 min", "Ice, 5 min"): a MANUAL item in its own
words, never dropped without a line (parse/read_implicit.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

TEXT = """Urea assay

Off-plate (screw-cap tubes):
1. 10 µL serum + 1.0 mL colour reagent, cap, invert 3x
2. {line}
3. Cool on ice 5 min

Plate:
4. Pipette 200 µL of each cooled tube into the plate
5. Read A520
"""


@pytest.mark.parametrize("line", [
    "Boiling water bath 15 min (caps loosened a quarter turn!)",
    "Water bath 15 min at 95 °C",
    "Ice, 5 min",
    "95 °C for 10 min (heat block)",
])
def test_a_verbless_bench_wait_is_listed_as_manual_work(line):
    protocol = parse_protocol(TEXT.format(line=line))
    assert line in [m.text for m in protocol.manual]
    assert [s.op for s in protocol.instrument] == ["dispense", "read"]


def test_a_verbless_wait_on_the_plate_is_still_a_plate_step():
    text = "Plate assay\n\n1. Add 100 µL substrate to each well.\n2. 37 °C, 30 min\n" \
           "3. Read at 405 nm.\n"
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "incubate", "read"]
