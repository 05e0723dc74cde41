"""A band of allowed wavelengths beside the read's own ("750 nm (650-750 nm acceptable)") is
no reference wavelength to subtract; a stated correction still is (issue 13: read details)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import ReadStep
from plateflow.parse import parse_protocol


def _read(sentence: str) -> ReadStep:
    steps = parse_protocol(f"Protein assay\n\n1. Add 200 µL of dye to each well.\n2. {sentence}\n"
                           ).instrument
    assert isinstance(steps[-1], ReadStep)
    return steps[-1]


@pytest.mark.parametrize("sentence, main", [
    ("Read absorbance at 750 nm (650–750 nm acceptable).", 750),
    ("Measure the OD at 562 nm (540-590 nm filters also work).", 562),
    ("Read at 595 nm (any filter from 570 to 610 nm may be used).", 595),
    ("Read at 450 nm; a 490 nm filter can be used instead.", 450),
])
def test_a_band_of_alternatives_is_no_reference(sentence, main):
    read = _read(sentence)
    assert read.wavelength_nm == main and read.reference_nm == []


@pytest.mark.parametrize("sentence, main, reference", [
    ("Read the absorbance at 450 nm with 570 nm correction.", 450, 570),
    ("Read at 450 nm and 630 nm.", 450, 630),
    ("Read OD450 (reference 620-650 nm).", 450, 620),
])
def test_a_stated_reference_stays(sentence, main, reference):
    read = _read(sentence)
    assert read.wavelength_nm == main and read.reference_nm[:1] == [reference]
