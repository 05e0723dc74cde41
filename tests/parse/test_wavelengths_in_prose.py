"""Excitation and emission said in prose ("excitation in the range 530-560 nm and emission
detection at about 590 nm"): each number keeps its role, and a range is one setting."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.quantities import find_wavelengths


@pytest.mark.parametrize("text, roles", [
    ("Read with excitation in the range 530-560 nm and emission detection at about 590 nm.",
     [(530.0, "excitation", [560.0]), (590.0, "emission", [])]),
    ("Measure at an excitation wavelength of 485 nm and an emission wavelength of 528 nm.",
     [(485.0, "excitation", []), (528.0, "emission", [])]),
    ("Set the excitation filter to 544 nm and the emission filter to 590 nm.",
     [(544.0, "excitation", []), (590.0, "emission", [])]),
    ("Use excitation between 530 and 560 nm and emission at approximately 590 nm.",
     [(530.0, "excitation", [560.0]), (590.0, "emission", [])]),
])
def test_each_number_keeps_its_role(text: str, roles: list) -> None:
    assert [(w.value, w.role, w.alternatives) for w in find_wavelengths(text)] == roles


def test_two_absorbance_wavelengths_are_no_range() -> None:
    assert [(w.value, w.alternatives) for w in find_wavelengths(
        "Read the absorbance at 450 and 570 nm.")] == [(450.0, []), (570.0, [])]


def test_a_prose_fluorescence_read_gets_both_settings() -> None:
    steps = parse_protocol(
        "Add 50 µL of working solution to each well and incubate 30 min at room temperature "
        "in the dark. Measure the fluorescence with excitation in the range 530-560 nm and "
        "emission detection at about 590 nm.").instrument
    read = next(s for s in steps if isinstance(s, ReadStep))
    assert (read.excitation_nm, read.emission_nm) == (530.0, 590.0)
