"""A reference wavelength stated in a sentence of its own after the read ("We also read 690 nm
as a reference and subtract it"): it is the read's reference, not a second read
(plateflow/parse/read_passes.py, plateflow/parse/wavelengths.py).  Our own texts."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import ReadStep
from plateflow.parse import parse_protocol

TEXTS = [
    "Add 100 µL TMB to each well. Incubate 15 min. Read absorbance at 450 nm. We also read "
    "630 nm as a reference on each plate and subtract it.",
    "1. Add 50 µL substrate per well.\n2. Read the plate at 405 nm.\n3. Also measure 490 nm "
    "as the reference wavelength.\n",
    "Pipette 150 µL of reagent into each well and wait 10 min. Read at 595 nm; 750 nm is "
    "read as well, as background.",
]


@pytest.mark.parametrize("text", TEXTS)
def test_reference_sentence_joins_the_read(text: str) -> None:
    reads = [s for s in parse_protocol(text).instrument if isinstance(s, ReadStep)]
    assert len(reads) == 1
    assert reads[0].wavelength_nm in (450, 405, 595)
    assert reads[0].reference_nm in ([630], [490], [750])


def test_a_second_read_of_its_own_stays() -> None:
    text = "Add 100 µL substrate per well. Read at 405 nm. Incubate 30 min. Read at 405 nm again."
    reads = [s for s in parse_protocol(text).instrument if isinstance(s, ReadStep)]
    assert len(reads) == 2
