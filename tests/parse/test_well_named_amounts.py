"""A verbless amount into wells the clause names ("20 µL lysate into B2-G10", "Blanks: 30 µL
buffer, H1-H12") is plate work even before the text names the plate or adds anything to it
(plateflow/parse/read_implicit.py).  Our own texts."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.bench import step_to_bench

TEXTS = [
    ("Growth check\n\nThen 20 uL diluted culture into B2-G10. Read at 600 nm.\n", 20, 54),
    ("Quick assay\n\nCalibrators: 15 µL, A1-B6 (in duplicate). Then add 150 µL reagent to "
     "all wells and read at 340 nm.\n", 15, 12),
    ("Notes from Tuesday\n\nFirst 40 ul extract in C1-C12; incubate 10 min; read 415 nm.\n", 40,
     12),
]


@pytest.mark.parametrize(("text", "volume", "wells"), TEXTS)
def test_amount_into_named_wells_is_a_dispense(text: str, volume: float, wells: int) -> None:
    steps = parse_protocol(text).instrument
    first = steps[0]
    assert isinstance(first, DispenseStep) and first.volume_ul == volume
    assert len((step_to_bench(first) or {}).get("wells", [])) == wells


def test_bench_amounts_with_no_wells_stay_bench_work() -> None:
    text = "Buffer\n\n500 µL stock into 9.5 mL water. Add 100 µL of it to each well. Read 450 nm.\n"
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert [d.volume_ul for d in dispenses] == [100]
