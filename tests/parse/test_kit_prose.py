"""Kit-manual prose: a wait written into the read, the amount of a liquid written as a total
volume, recipe tables announced by a preparation sentence, a capitalized noun that is no verb.
"""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.segment import segment


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize(("sentence", "seconds"), [
    ("Read the plate after 5 minutes at 450 nm.", 300.0),
    ("Measure the absorbance after 10 min at 405 nm.", 600.0),
    ("After 20 minutes, read the plate at 490 nm.", 1200.0),
    ("Record the fluorescence after another 2 h (ex 485 nm, em 528 nm).", 7200.0),
])
def test_a_read_after_a_time_waits_first(sentence: str, seconds: float) -> None:
    steps = _steps(f"Add 50 µL of substrate to each well.\n{sentence}\n")
    assert [s["op"] for s in steps] == ["dispense", "incubate", "read"]
    assert steps[1]["duration_s"] == seconds


@pytest.mark.parametrize("sentence", [
    "Read within 30 min after adding the stop solution, at 450 nm.",
    "Read at 450 nm no later than 10 minutes after stopping.",
    "Incubate 15 min. Read after 15 minutes at 450 nm.",
])
def test_a_deadline_or_a_restated_wait_adds_no_wait(sentence: str) -> None:
    steps = _steps(f"Add 50 µL of substrate to each well.\n{sentence}\n")
    assert [s["op"] for s in steps].count("incubate") <= 1
    assert steps[-1]["op"] == "read"


@pytest.mark.parametrize(("sentence", "liquid", "volume"), [
    ("Aliquot a total volume of 5 µl of your enzyme samples to at least two wells.",
     "enzyme samples", 5.0),
    ("Pipette a total volume of 20 µL of the diluted serum into each well.",
     "diluted serum", 20.0),
    ("Add a final volume of 50 µl of lysate per well.", "lysate", 50.0),
])
def test_a_total_volume_of_a_named_liquid_is_its_amount(sentence: str, liquid: str,
                                                        volume: float) -> None:
    steps = _steps(f"{sentence}\nRead at 450 nm.\n")
    assert steps[0]["op"] == "dispense" and liquid in steps[0]["reagent"]
    assert steps[0]["volume_ul"] == volume


def test_a_final_volume_in_the_well_is_still_no_addition() -> None:
    steps = _steps("Add 50 µL of sample to each well, so the final volume is 150 µL in each "
                   "well.\nRead at 450 nm.\n")
    assert steps[0]["volume_ul"] == 50.0


@pytest.mark.parametrize("announce", [
    "In a tube, prepare the reaction cocktail according to the table below:",
    "Make the detection premix in a 15 mL tube using the following table.",
    "Just before use, combine the reagents in a tube as follows:",
])
def test_rows_of_an_announced_recipe_are_no_plate_steps(announce: str) -> None:
    text = ("Add 10 µL of sample to each well.\n"
            f"{announce}\n"
            "Reagent 24 wells 48 wells Buffer 2ml 4ml Enzyme 100µl 200µl Dye 50µl 100µl\n"
            "Add 90 µL of the cocktail to each well.\nRead at 570 nm.\n")
    volumes = [s.get("volume_ul") for s in _steps(text) if s["op"] == "dispense"]
    assert volumes == [10.0, 90.0]


@pytest.mark.parametrize("sentence", [
    "Prepare the Assay Master Mix according to the table below.",
    "Store the Enzyme Mix aliquots at -20 °C.",
    "Keep the Substrate Mix at 4 °C and Add all reagents later.",
])
def test_a_capitalized_noun_before_a_word_starting_with_a_is_no_new_sentence(
        sentence: str) -> None:
    raws = [s.raw for s in segment(sentence + "\n").sentences]
    assert not any(r.startswith("Mix ") for r in raws)


@pytest.mark.parametrize("sentence", [
    "Allow reagents and assay plate to come to room temperature.",
    "Let the buffers and the plate to reach room temperature.",
    "Bring kit components and microplate to warm to 22 °C.",
])
def test_equilibrating_reagents_and_plate_is_no_timed_wait(sentence: str) -> None:
    steps = _steps(f"Add 50 µL of sample to each well.\n{sentence}\nRead at 450 nm.\n")
    assert [s["op"] for s in steps] == ["dispense", "read"]
