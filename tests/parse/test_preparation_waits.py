"""A wait inside a sentence of bench preparation ("Reconstitute the standard with 1 mL
diluent, wait 15 min, then dilute in tubes") is the preparation's, not the plate's; a
sentence opened by "Meanwhile" is read by its verb (issue 13: what is plate work)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol

HEAD = ("Sandwich ELISA\n\n1. Add 100 µL of capture antibody to each well.\n"
        "2. Wash 3 times with 300 µL wash buffer.\n")


@pytest.mark.parametrize("sentence", [
    "3. Reconstitute the standard with 1 mL of diluent, wait 15 minutes, then make serial "
    "dilutions in tubes.",
    "3. Meanwhile prepare the standard curve: reconstitute the standard with 1 ml of assay "
    "diluent, wait 15 minutes, then make 6 serial 1:2 dilutions.",
    "3. Thaw the samples, let them stand for 10 min at room temperature, then vortex.",
    "3. Dissolve the substrate tablet in 20 mL buffer and wait 5 min.",
])
def test_a_wait_in_the_preparation_is_no_plate_step(sentence):
    protocol = parse_protocol(HEAD + sentence + "\n4. Read at 450 nm.\n")
    assert not any(isinstance(s, IncubateStep) for s in protocol.instrument)
    assert not any(isinstance(s, DispenseStep) and s.volume_ul == 1000
                   for s in protocol.instrument)
    assert protocol.manual


@pytest.mark.parametrize("sentence", [
    "3. Add 100 µL of TMB to each well and wait 15 minutes.",
    "3. Meanwhile, add 50 µL of buffer to each well; wait 15 minutes.",
    "3. Centrifuge the plate 1 min at 500 x g, then incubate 15 min at RT.",
    "3. Spin the plate briefly and incubate for 15 min.",
])
def test_a_wait_after_plate_work_stays(sentence):
    steps = parse_protocol(HEAD + sentence + "\n4. Read at 450 nm.\n").instrument
    assert any(isinstance(s, IncubateStep) and s.duration_s == 900 for s in steps)
