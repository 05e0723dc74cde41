""""Use <tool> <setting> to <step>": the setting said with the tool belongs to the step ("Use
the microplate reader at 405 nm to measure": a read at 405 nm; plateflow/parse/read_patterns.py
``use_purpose``)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.read_patterns import use_purpose

START = "Add 50 µL of sample to each well. Add 50 µL of substrate to each well. "


@pytest.mark.parametrize("text, nm", [
    ("Use microplate reader at 405nm to measure.", 405),
    ("Use the plate reader in 490 nm to measure the absorbance value.", 490),
    ("Finally use a photometer set to 562 nm to read the plate.", 562),
])
def test_the_read_keeps_the_tools_wavelength(text, nm):
    reads = [s for s in parse_protocol(START + text + " Read again at 630 nm.").instrument
             if s.op == "read"]
    assert reads and reads[0].wavelength_nm == nm


@pytest.mark.parametrize("obj, step", [
    ("a multichannel pipette to add 100 µL of TMB", "add 100 µL of TMB"),
    ("the reader to read at 450 nm", "read at 450 nm"),  # the step names its own
    ("microplate reader at 405nm to measure.", "measure with microplate reader at 405nm"),
])
def test_only_a_tools_wavelength_is_carried(obj, step):
    assert use_purpose(obj) == step


def test_no_purpose_is_none():
    assert use_purpose("the pre-coated plate") is None
