"""Parts of a step in unusual places: the destination before the liquid, a volume that is
incubated in the wells, "start the reaction by adding X", an adverb before "diluted"."""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.reagents import clean_phrase


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize(("sentence", "liquid", "volume"), [
    ("Add to each well, 100 µl of the goat anti-mouse conjugate and incubate at 37 °C for 1 h.",
     "goat anti-mouse conjugate", 100.0),
    ("Pipette into all wells 50 µL of biotinylated tracer, which was diluted 1:200 before.",
     "biotinylated tracer", 50.0),
    ("Dispense to the wells, 75 µl of the developing reagent, then wait 20 min.",
     "developing reagent", 75.0),
])
def test_a_destination_between_verb_and_liquid(sentence: str, liquid: str,
                                               volume: float) -> None:
    steps = _steps(f"Wash the plate 3 times.\n{sentence}\nRead at 450 nm.\n")
    dispense = next(s for s in steps if s["op"] == "dispense")
    assert liquid in dispense["reagent"]
    assert dispense["volume_ul"] == volume


@pytest.mark.parametrize(("sentence", "liquid", "volume", "seconds"), [
    ("Incubate 50 µL of capture antibody in each well overnight at 4 °C.",
     "capture antibody", 50.0, 28800.0),
    ("Incubate aliquots of 100 µl antigen in a 96-well plate for 2 h at 37 °C.",
     "antigen", 100.0, 7200.0),
    ("Incubate 75 µl aliquots of the coating peptide in the wells for 90 min.",
     "coating peptide", 75.0, 5400.0),
])
def test_a_volume_incubated_in_the_wells_is_added_first(sentence: str, liquid: str,
                                                        volume: float, seconds: float) -> None:
    steps = _steps(f"{sentence}\nWash the plate 3 times.\nRead at 450 nm.\n")
    assert steps[0]["op"] == "dispense" and liquid in steps[0]["reagent"]
    assert steps[0]["volume_ul"] == volume
    assert steps[1]["op"] == "incubate" and steps[1]["duration_s"] == seconds


@pytest.mark.parametrize("sentence", [
    "Incubate the plate for 1 h at 37 °C.",
    "Incubate for 30 min at room temperature.",
    "Incubate 100 µL of sample with 50 µL of reagent in a tube for 10 min.",
])
def test_a_plain_wait_is_not_an_addition(sentence: str) -> None:
    steps = _steps(f"Add 50 µL of sample to each well.\n{sentence}\nRead at 450 nm.\n")
    assert [s["op"] for s in steps].count("dispense") == 1


@pytest.mark.parametrize(("sentence", "liquid"), [
    ("Immediately initiate the reaction by adding 100 µL of master mix to the wells.",
     "master mix"),
    ("Start the enzymatic reaction by adding 20 µl of substrate to each well.", "substrate"),
    ("Develop the colour by adding 50 µL of chromogen per well.", "chromogen"),
])
def test_start_the_reaction_by_adding(sentence: str, liquid: str) -> None:
    steps = _steps(f"Add 50 µL of sample to each well.\n{sentence}\nRead at 450 nm.\n")
    assert steps[1]["op"] == "dispense" and liquid in steps[1]["reagent"]


@pytest.mark.parametrize(("phrase", "name"), [
    ("the serially diluted protein in PBST", "serially diluted protein"),
    ("the properly diluted conjugate", "properly diluted conjugate"),
    ("the appropriately diluted sera", "appropriately diluted sera"),
])
def test_an_adverb_before_diluted_keeps_the_name(phrase: str, name: str) -> None:
    assert clean_phrase(phrase).startswith(name)
