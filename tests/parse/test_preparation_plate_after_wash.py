"""A preparation plate whose mixtures go into the assay plate after the assay plate's own
wash ("Incubate this pre-incubation plate 1 h. This plate is never washed." / "Wash the
assay plate." / "Transfer 100 µL of the pre-incubated mixtures to the assay plate"): the
move comes from the preparation plate worked in before the wash, and a sentence that denies
assay work ("never washed") does not make the plate an assay plate. Its incubation is bench
work, not a second wait of the assay plate."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol

TEXTS = [
    ("1. Wash the coated plate 3 times with 300 uL PBST.\n"
     "2. Block with 300 uL of blocking buffer per well for 1 h at room temperature.\n"
     "3. Meanwhile dilute the sera 1:50 in a polypropylene plate and mix them 1:1 with the "
     "tracer. Incubate this pre-incubation plate for 45 min at room temperature. This plate "
     "is never washed.\n"
     "4. Wash the assay plate 3 times with 300 uL PBST.\n"
     "5. Transfer 100 uL per well of the pre-incubated mixtures to the assay plate.\n"
     "6. Incubate 30 min at room temperature.\n7. Read at 450 nm.\n"),
    ("- Coat the assay plate with 100 uL of antigen per well overnight at 4 °C.\n"
     "- Mix samples 1:1 with conjugate in the dilution plate and incubate it for 45 min at "
     "37 °C; the dilution plate is not washed.\n"
     "- Wash the assay plate four times with 250 uL of wash buffer.\n"
     "- Transfer 50 uL of each mixture to the assay plate.\n"
     "- Incubate 30 min at 37 °C.\n- Read absorbance at 450 nm.\n"),
    ("Step 1: Add 200 uL of blocking buffer to each well of the ELISA plate; 1 h at RT.\n"
     "Step 2: In the mixing plate, combine 60 uL of sample with 60 uL of detection antibody "
     "and incubate for 45 min at RT (never wash this plate).\n"
     "Step 3: Wash the ELISA plate 3 times with 300 uL PBS-T.\n"
     "Step 4: Move 100 uL of the pre-incubated samples to the ELISA plate.\n"
     "Step 5: Incubate 30 min at RT.\nStep 6: Read at 450 nm.\n"),
]


@pytest.mark.parametrize("text", TEXTS)
def test_the_preparation_plates_wait_is_no_step(text):
    waits = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert 2700 not in [s.duration_s for s in waits]


@pytest.mark.parametrize("text", TEXTS)
def test_the_mixtures_go_into_the_assay_plate(text):
    steps = parse_protocol(text).instrument
    moved = [s for s in steps if isinstance(s, DispenseStep) and s.from_layout]
    assert len(moved) == 1
