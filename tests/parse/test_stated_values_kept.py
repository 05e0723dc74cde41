"""A stated value is never thrown away (issue 15, point 10, the parser side).

An out-of-range temperature or per-well volume reaches the structured protocol, so that the
compiler's limits refuse it with a message naming it; an instruction the text states twice
stays two steps.
"""

from __future__ import annotations

import pytest

from plateflow.compile.compiler import compile_protocol
from plateflow.errors import CompileError
from plateflow.model.layout import default_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse.parser import parse_protocol


def _compile_error(text: str) -> str:
    protocol = parse_protocol(text)
    with pytest.raises(CompileError) as caught:
        compile_protocol(protocol, default_layout(), load_platform())
    return str(caught.value)


@pytest.mark.parametrize(("sentence", "value"), [
    ("Incubate the plate at 500 °C for 10 min.", 500.0),
    ("Leave the strips for 15 minutes at 212 degrees C.", 212.0),
    ("Keep the plate at 180°C for 1 h.", 180.0),
    ("Incubate at -120 °C for 5 min.", -120.0),
])
def test_an_impossible_temperature_is_kept_and_refused(sentence: str, value: float) -> None:
    text = f"Add 50 µL of buffer B to each well.\n{sentence}\nRead at 450 nm.\n"
    incubations = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert incubations and incubations[0].temperature_c == value
    message = _compile_error(text)
    assert f"{value:g} °C" in message and "heating plate" in message


@pytest.mark.parametrize(("sentence", "volume"), [
    ("Add 5000 µL of reagent A to each well.", 5000.0),
    ("Pipette 2.5 mL of the conjugate per well.", 2500.0),
    ("Dispense 1500 µl/well of substrate.", 1500.0),
])
def test_an_oversized_per_well_volume_is_kept_and_refused(sentence: str, volume: float) -> None:
    text = f"{sentence}\nIncubate 10 min.\nRead at 450 nm.\n"
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert dispenses and dispenses[0].volume_ul == volume
    assert not any("no volume" in w for w in dispenses[0].warnings)
    message = _compile_error(text)
    assert f"{volume:g} µL" in message


def test_a_reservoir_fill_in_millilitres_is_no_well_volume() -> None:
    text = ("Pour 10 mL of TMB into the reservoir.\nAdd 100 µL of TMB to each well.\n"
            "Read at 450 nm.\n")
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert [d.volume_ul for d in dispenses] == [100.0]


@pytest.mark.parametrize("line", [
    "Add 50 µL of reagent A to each well.",
    "Pipette 25 µl detection antibody into all wells.",
    "Dispense 100 µL of the sample diluent per well.",
])
def test_an_addition_stated_twice_is_two_dispenses(line: str) -> None:
    text = f"{line}\n{line}\nRead at 450 nm.\n"
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert len(dispenses) == 2


def test_many_identical_additions_overfill_the_well() -> None:
    text = "Add 100 µL of reagent A to each well.\n" * 12 + "Read at 450 nm.\n"
    dispenses = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert len(dispenses) == 12
    assert "would hold" in _compile_error(text)


@pytest.mark.parametrize(("first", "second"), [
    ("Read at 450 nm.", "Read at 450 nm."),
    ("Measure the absorbance at 405 nm.", "Measure the absorbance at 405 nm."),
    ("Read the fluorescence at 485/528 nm.", "Read the fluorescence at 485/528 nm."),
])
def test_a_read_stated_twice_is_two_reads(first: str, second: str) -> None:
    text = f"Add 50 µL of substrate to each well.\n{first}\n{second}\n"
    reads = [s for s in parse_protocol(text).instrument if isinstance(s, ReadStep)]
    assert len(reads) == 2


def test_a_read_restated_without_its_wavelength_still_merges() -> None:
    text = "Add 50 µL of substrate to each well.\nRead the plate.\nRead at 450 nm.\n"
    reads = [s for s in parse_protocol(text).instrument if isinstance(s, ReadStep)]
    assert [r.wavelength_nm for r in reads] == [450.0]
