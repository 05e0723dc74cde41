"""A wavelength the text states is never dropped: "1200 nm" reaches the reader's limit.

Four-digit wavelengths with their unit are read (near-infrared dyes, typing slips such as
"4500 nm"), so that the compiler refuses them with the reader's range instead of saying that
no wavelength was given; three digits with a unit under 200 nm stay no wavelength ("150 nm
beads" is a size).
"""

from __future__ import annotations

import pytest

from plateflow.compile.compiler import compile_protocol
from plateflow.errors import CompileError
from plateflow.model.layout import default_layout
from plateflow.model.platform import load_platform
from plateflow.parse import parse_protocol
from plateflow.parse.wavelengths import find_wavelengths


@pytest.mark.parametrize("text, values", [
    ("Read the absorbance at 1200 nm.", [1200.0]),
    ("Measure OD at 4500 nm (typo for 450).", [4500.0]),
    ("read fluorescence, Ex 485 nm / Em 1100 nm", [485.0, 1100.0]),
    ("Read at 450 nm with 150 nm beads in the wells.", [450.0]),
])
def test_stated_wavelengths_are_found(text, values):
    assert sorted(h.value for h in find_wavelengths(text)) == sorted(values)


@pytest.mark.parametrize("read, words", [
    ("Read the absorbance at 1200 nm.", ["1200 nm", "absorbance range"]),
    ("Read fluorescence at Ex 485 nm / Em 1100 nm.", ["emission", "1100 nm", "fluorescence range"]),
    ("Measure fluorescence, excitation 210 nm, emission 460 nm.", ["excitation", "210 nm"]),
])
def test_the_compiler_refuses_a_wavelength_beyond_the_reader(read, words):
    protocol = parse_protocol(f"1. Add 100 µL of sample to each well.\n2. {read}\n")
    with pytest.raises(CompileError) as refused:
        compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    for word in words:
        assert word in str(refused.value)


def test_a_reader_without_stated_optics_takes_any_fluorescence_wavelength():
    # the OT-2's fluorescence reads are done by hand on the user's bench reader
    protocol = parse_protocol("1. Add 100 µL of sample to each well.\n"
                              "2. Read fluorescence at Ex 485 nm / Em 1100 nm.\n")
    assert compile_protocol(protocol, default_layout(), load_platform("opentrons-ot2")).commands
