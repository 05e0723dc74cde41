"""A transcribed voice memo: numbers of a hundred and more said in words ("a hundred
microliters", "read at four-fifty"), a temperature said with no unit ("two hours at
thirty-seven", "back in the incubator, 37, overnight"), and wells as the subject of an
addition in a run-on sentence ("..., the edge wells just get 200 µL of water") or resumed by a
pronoun ("H1 to H6, those get 50 µL of buffer")."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.spoken_numbers import spoken_numbers_as_digits

_START = "Add 50 µL of sample to each well of the plate. "


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(_START + text))["instrument"][1:]


@pytest.mark.parametrize("words, digits", [
    ("pipette a hundred microliters", "pipette 100 microliters"),
    ("Two hundred and fifty µL of buffer", "250 µL of buffer"),
    ("one hundred twenty-five", "125"),
    ("read at four-fifty, reference six-twenty", "read at 450, reference 620"),
    ("at five-sixty-two or four-oh-five", "at 562 or 405"),
])
def test_hundreds_and_digit_groups_become_digits(words: str, digits: str) -> None:
    assert spoken_numbers_as_digits(words) == digits


@pytest.mark.parametrize("text", [
    "thirty-seven degrees, a ninety-six well plate, twenty-five minutes",
    "a one-to-one mix, a two-step wash, a hundred-fold dilution",
    "line one\nline two hundred",
])
def test_numbers_below_a_hundred_and_other_words_stay(text: str) -> None:
    assert spoken_numbers_as_digits(text) == text.replace("line two hundred", "line 200")


@pytest.mark.parametrize("text, volume", [
    ("Then you put a hundred microliters of substrate in each well.", 100),
    ("Add two hundred and fifty microliters of wash buffer into every well.", 250),
    ("Then pipette one hundred twenty-five microliters of diluent per well.", 125),
])
def test_a_spoken_volume_is_read(text: str, volume: int) -> None:
    steps = _steps(text)
    assert [(s["op"], s["volume_ul"]) for s in steps] == [("dispense", volume)]


@pytest.mark.parametrize("text, wl, ref", [
    ("And read it at four-fifty with the reference at six-fifty.", 450, 650),
    ("Then read the absorbance at four-oh-five, reference at six-twenty.", 405, 620),
    ("Read at five-seventy.", 570, None),
])
def test_a_spoken_wavelength_is_read(text: str, wl: int, ref: int | None) -> None:
    step = _steps(text)[-1]
    assert (step["op"], step["wavelength_nm"], step.get("reference_nm")) == ("read", wl, ref)


@pytest.mark.parametrize("text, seconds, celsius", [
    ("Then two hours at thirty-seven, check it after that.", 7200, 37),
    ("Incubate 30 minutes at twenty-five on the bench.", 1800, 25),
    ("Then back in the incubator, 37, overnight.", None, 37),
])
def test_a_temperature_said_without_its_unit(text: str, seconds: int | None,
                                             celsius: int) -> None:
    step = _steps(text)[-1]
    assert step["op"] == "incubate" and step["temperature_c"] == celsius
    if seconds is not None:
        assert step["duration_s"] == seconds


def test_a_lone_number_outside_a_wait_is_no_temperature() -> None:
    steps = _steps("Wash the plate, 3, 4 times with PBS.")
    assert all("temperature_c" not in s for s in steps)


@pytest.mark.parametrize("text, wells", [
    ("Put 100 µL of medium in the inner wells, the edge wells just get 200 µL of water.", None),
    ("Fill the plate with 100 µL of cells, row H then receives 100 µL of medium.",
     [f"H{c}" for c in range(1, 13)]),
    ("Pipette 80 µL of samples, the blank wells only get 80 µL of water.", None),
])
def test_wells_as_subject_after_a_comma_are_another_addition(
        text: str, wells: list[str] | None) -> None:
    steps = _steps(text)
    assert [(s["op"], s["volume_ul"]) for s in steps][-1][0] == "dispense"
    assert len(steps) == 2 and steps[1]["reagent"].split()[0] in {"water", "medium"}
    if wells is not None:
        assert steps[1]["wells"] == wells


@pytest.mark.parametrize("text, reagent, wells", [
    ("Oh, and H1 to H6, those get 50 µL of buffer instead.", "buffer",
     [f"H{c}" for c in range(1, 7)]),
    ("And A12 to D12, these receive 25 µL of standard.", "standard",
     ["A12", "B12", "C12", "D12"]),
    ("Then wells B2, B3 and B4, they get 10 µL of drug.", "drug", ["B2", "B3", "B4"]),
])
def test_wells_resumed_by_a_pronoun(text: str, reagent: str, wells: list[str]) -> None:
    steps = _steps(text)
    assert len(steps) == 1 and steps[0]["op"] == "dispense"
    assert reagent in steps[0]["reagent"] and steps[0]["wells"] == wells


@pytest.mark.parametrize("text, ref", [
    ("Read at 450 with the reference at 650.", 650),
    ("Read it at 405 nm, reference 570.", 570),
    ("Measure the plate at 490 nm, correction at 630.", 630),
])
def test_a_bare_reference_ends_the_sentence(text: str, ref: int) -> None:
    assert _steps(text)[-1]["reference_nm"] == ref
