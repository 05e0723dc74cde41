"""A block of "key: value" lines whose value holds several sentences ("Standard wells: add 10
µL standard. Sample wells: add 10 µL sample."): each sentence is read on its own, as a table
cell's are (plateflow/parse/sentence_reader.py).  Our own texts."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

TEXTS = [
    "Procedure\n(1) Blank wells: add 20 µL water. Test wells: add 20 µL serum.\n"
    "    Control wells: add 20 µL control serum.\n(2) Add 200 µL reagent to every well.\n",
    "Steps\n1. Blank wells: pipette 30 µL buffer. Dilution wells: pipette 30 µL of the "
    "dilutions.\n   Background wells: pipette 30 µL of the blank.\n2. Read at 340 nm.\n",
    "Method\na) Standard wells: add 15 µL standard. Sample wells: add 15 µL sample.\n"
    "   Reagent wells: add 60 µL chromogen.\nb) Read at 505 nm.\n",
]


@pytest.mark.parametrize("text", TEXTS)
def test_each_sentence_of_a_value_is_a_step(text: str) -> None:
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert len(dispenses) >= 3
    assert not any(". " in d.reagent for d in dispenses), [d.reagent for d in dispenses]
