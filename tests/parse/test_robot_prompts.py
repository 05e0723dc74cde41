"""Robot-run descriptions: what the user is prompted to do, passives opened by a noun that
looks like a verb, supernatants moved to another plate, a wavelength stated only once."""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.word_order import robot_prompt


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("sentence", [
    "The user is prompted to move the assay plate to the Magnetic Module.",
    "User is asked to bring the working plate back to the heater-shaker module.",
    "Move the plate to slot 4.",
])
def test_moving_the_plate_between_modules_is_no_step(sentence: str) -> None:
    assert robot_prompt(sentence) == ""


@pytest.mark.parametrize("sentence", [
    "User is prompted to move the final plate to a microplate reader.",
    "The operator is instructed to take the plate to the plate reader.",
    "Bring the stopped plate to the spectrophotometer.",
])
def test_taking_the_plate_to_a_reader_is_a_read(sentence: str) -> None:
    assert robot_prompt(sentence).startswith("Read the plate")


@pytest.mark.parametrize(("sentence", "liquid", "volume"), [
    ("User is prompted to place the sample plate pre-loaded with lysates (50 µL per lysate) "
     "on slot 1.", "lysates", 50.0),
    ("Place the assay plate, prefilled with 100 µL of standards, on the deck.", "standards",
     100.0),
    ("The user is asked to load the plate pre-loaded with sera (20 µl per serum) onto the "
     "magnet.", "sera", 20.0),
])
def test_a_preloaded_plate_holds_its_liquid(sentence: str, liquid: str, volume: float) -> None:
    steps = _steps(f"1. {sentence}\n2. Add 50 µL of conjugate to each well.\n3. Read at 450 nm.\n")
    assert steps[0]["op"] == "dispense" and liquid in steps[0]["reagent"]
    assert steps[0]["volume_ul"] == volume


@pytest.mark.parametrize(("sentence", "reagent"), [
    ("Stop Solution (50 µL per well) is added into the working plate.", "stop"),
    ("Wash Buffer (300 µL per well) is dispensed into every well.", "wash"),
    ("Block Buffer (200 µl per well) is added to the plate.", "block"),
])
def test_a_passive_opened_by_a_verb_like_noun(sentence: str, reagent: str) -> None:
    steps = _steps(f"Add 50 µL of substrate to each well.\n{sentence}\nRead at 450 nm.\n")
    assert len(steps) == 3
    assert reagent in str(steps[1].get("reagent", "")).lower()


@pytest.mark.parametrize("sentence", [
    "The supernatant (100 µL per well) in each well is transferred to the final plate.",
    "Transfer the contents of each well to a fresh flat-bottom plate.",
    "The liquid in all wells is transferred to the reading plate.",
])
def test_liquid_moved_out_of_the_wells_is_a_transfer(sentence: str) -> None:
    steps = _steps(f"Add 50 µL of substrate to each well.\n{sentence}\nRead at 450 nm.\n")
    assert [s["op"] for s in steps] == ["dispense", "transfer", "read"]


def test_a_read_without_wavelength_takes_the_only_one_the_text_states() -> None:
    text = ("The signal is measured on a plate reader at 405 nm.\n"
            "1. Add 50 µL of substrate to each well.\n"
            "2. The user is prompted to move the plate to a microplate reader.\n")
    reads = [s for s in _steps(text) if s["op"] == "read"]
    assert reads == [{"op": "read", "mode": "absorbance", "wavelength_nm": 405.0}]


def test_two_stated_wavelengths_leave_the_read_for_the_user() -> None:
    text = ("Signals can be read at 405 nm or at 450 nm.\n"
            "1. Add 50 µL of substrate to each well.\n"
            "2. Bring the plate to the plate reader.\n")
    reads = [s for s in _steps(text) if s["op"] == "read"]
    assert reads and "wavelength_nm" not in reads[0]
