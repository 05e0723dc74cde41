"""After "then", a liquid's name and its volume are the next step: "wash 3x, then TMB 100ul".

A note writes the liquid first and its volume after it; after a wash with no volume of its
own, "then TMB 100ul, 10 min RT" was read as the wash's liquid and volume (a wash of 100 µL
with "dark") and the addition and its wait were lost.
"""

from __future__ import annotations

import pytest

from plateflow.parse.clauses import split_clauses
from tests.parse.step_shapes import shapes


@pytest.mark.parametrize(("sentence", "volume"), [
    ("wash 3x, then TMB 100ul, 10 min RT in the dark", 100.0),
    ("flick out and wash 4 times then substrate 50 ul, 20 min RT", 50.0),
    ("wash twice with PBS, then pNPP soln 75 ul, 15 min at 37 C", 75.0),
])
def test_a_named_volume_after_then_is_an_addition(sentence: str, volume: float) -> None:
    text = f"Note\n\nadd 100 ul sample per well, 1 h RT\n\n{sentence}\n"
    ops = shapes(text)
    assert ops[2] == ("wash",)
    assert ops[3] == ("dispense", volume)
    assert ops[4][0] == "incubate"


@pytest.mark.parametrize("sentence", [
    "add 50 ul of buffer then 50 ul of sample",
    "mix the standards and samples 1:1, then dilute further in PBS",
    "the cofactor mix is dispensed; the assay is then started with 10 µL of substrate",
    "the wells then get 50 µL more, plate by plate",
])
def test_no_named_volume_no_cut_of_its_own(sentence: str) -> None:
    pieces = split_clauses(sentence)
    assert not any(p.lower().startswith(("sample", "pbs", "started", "get")) for p in pieces)
