"""An order phrase names an earlier addition's order, not a liquid: it adds nothing.

"Add 50 uL of Stop Solution to each well, in the same order as the substrate was added" read
its passive "the substrate was added" as a second addition (of an unnamed liquid, which the
run then filled with the samples, after the stop).
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.verbs import clause_verb

_BEFORE = "Plate assay\n\nAdd 100 uL of TMB to each well.\nIncubate for 15 min in the dark.\n"


@pytest.mark.parametrize("sentence", [
    "Add 50 uL of stop solution to each well, in the same order as the substrate was added.",
    "Pipette 100 uL of 1 M H2SO4 into every well, in the order the chromogen was pipetted.",
    "Stop the reaction with 50 uL of 2 N sulfuric acid per well, following the same sequence "
    "as the TMB was dispensed.",
    "Add 50 uL stop reagent to all wells, keeping the same order in which the substrate was "
    "added, then read at once at 450 nm.",
    "Add 50 uL of 0.5 M HCl to each well in the same manner as the TMB was dispensed.",
])
def test_an_order_phrase_adds_nothing(sentence: str) -> None:
    steps = parse_protocol(f"{_BEFORE}{sentence}\n").instrument
    dispenses = [s for s in steps if s.op == "dispense"]
    assert len(dispenses) == 2  # the TMB and the stop, no third addition
    assert dispenses[1].volume_ul in {50.0, 100.0}
    assert not any("unnamed" in s.reagent or "sequence" in s.reagent for s in dispenses)


@pytest.mark.parametrize("clause", [
    "in the same order as the substrate was added.",
    "following the same sequence as the TMB was pipetted",
    "in the order the conjugate was dispensed",
    "maintaining the same timing as the substrate was pipetted",
])
def test_the_passive_after_an_order_phrase_is_no_verb(clause: str) -> None:
    assert clause_verb(clause) is None


def test_a_passive_before_an_order_phrase_is_still_the_step() -> None:
    hit = clause_verb("Stop solution was added in the same order as the substrate.")
    assert hit is not None and hit.lemma == "add" and hit.form == "passive"
