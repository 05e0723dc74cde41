"""A reference wavelength with no unit and its word after it: "read 450 with 650 ref".

A note names the reference by the word after the number ("630 ref", "490 reference",
"(690 corr)"); the read kept its main wavelength and lost the reference.  After the number
the word must end the phrase: "200 reference wells" names no wavelength.
"""

from __future__ import annotations

import pytest

from plateflow.parse.wavelengths import find_wavelengths


@pytest.mark.parametrize(("text", "main", "reference"), [
    ("read 450 with 650 ref on the reader", 450.0, 650.0),
    ("read at 405 nm, 490 reference", 405.0, 490.0),
    ("measure 540 (690 corr.)", 540.0, 690.0),
])
def test_a_number_before_its_reference_word(text: str, main: float, reference: float) -> None:
    roles = {hit.value: hit.role for hit in find_wavelengths(text)}
    assert roles.get(reference) == "reference"
    assert roles.get(main, "") != "reference"


@pytest.mark.parametrize("text", [
    "add 100 ul to the 200 reference wells",
    "use 500 reference standards per run",
    "load 300 ref samples",
])
def test_a_number_before_a_noun_with_ref_is_no_wavelength(text: str) -> None:
    assert not [hit for hit in find_wavelengths(text) if hit.role == "reference"]
