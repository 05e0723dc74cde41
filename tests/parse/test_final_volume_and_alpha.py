"""'25 µL final per well' states the wells' final volume, never a liquid called 'final'; an
Alpha (AlphaLISA, AlphaScreen) read is luminescence even with its 680 nm excitation (issue 13:
what is plate work, read details)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep
from plateflow.parse import parse_protocol

TITLE = "No-wash immunoassay\n\n"


@pytest.mark.parametrize("line", [
    "Plate: 384-well white OptiPlate, 25 µL final per well.",
    "384-well plate, 40 µL total per well.",
    "Plate: half-area plate, 50 µl (final).",
])
def test_a_final_volume_is_no_addition(line):
    protocol = parse_protocol(TITLE + line + "\n1. Add 5 µL of sample to each well.\n"
                              "2. Read at 450 nm.\n")
    added = [s for s in protocol.instrument if isinstance(s, DispenseStep)]
    assert [s.reagent for s in added] == ["sample"]
    assert any("final" in m.text or "total" in m.text for m in protocol.manual)


@pytest.mark.parametrize("sentence", [
    "Read on the EnVision in Alpha mode (ex 680 nm / em 615 nm).",
    "Read the AlphaScreen signal.",
    "Measure the AlphaLISA signal (680 nm excitation, 615 nm emission).",
])
def test_an_alpha_read_is_luminescence(sentence):
    steps = parse_protocol(TITLE + "1. Add 10 µL of donor beads to each well.\n"
                           f"2. {sentence}\n").instrument
    assert isinstance(steps[-1], ReadStep) and steps[-1].mode == "luminescence"


def test_alpha_in_a_protein_name_is_no_alpha_read():
    steps = parse_protocol(TITLE + "1. Add 10 µL of anti-alpha-tubulin antibody to each well.\n"
                           "2. Read the absorbance at 450 nm.\n").instrument
    assert isinstance(steps[-1], ReadStep) and steps[-1].mode == "absorbance"
