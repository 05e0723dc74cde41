"""What is plate work (issue 13): a sentence opened by a tube, flask or cuvette is bench
work; inline HTML tags stay inside their words; a transfer from the plate to a new plate
is a transfer; "repeat this for tubes 3-6" is tube work."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, TransferStep
from plateflow.parse import parse_protocol
from plateflow.parse.clean import clean_inline

TITLE = "Assay\n\n"


def _protocol(text: str):
    return parse_protocol(TITLE + text)


@pytest.mark.parametrize("first", [
    "In a 50 mL conical tube, add 120 µL of glycerol to 9.8 mL of water.",
    "In a clean glass vial, add 100 µl of the extract and 1 mL of hexane.",
    "Into each cuvette, pipette 50 µL of reagent.",
])
def test_a_sentence_opened_by_a_vessel_is_bench_work(first):
    protocol = _protocol(f"{first}\nAdd 100 µL of sample to each well of the plate.")
    assert [s.reagent for s in protocol.instrument if isinstance(s, DispenseStep)] == ["sample"]
    assert protocol.manual


@pytest.mark.parametrize("raw, clean", [
    ("Add 100 µL H<sub>2</sub>SO<sub>4</sub> to each well", "Add 100 µL H2SO4 to each well"),
    ("50 µL of CH<sub>3</sub>OH", "50 µL of CH3OH"),
    ("Ca<sup>2+</sup> buffer <b>only</b>", "Ca2+ buffer only"),
])
def test_inline_tags_stay_inside_their_words(raw, clean):
    assert clean_inline(raw) == clean


@pytest.mark.parametrize("text", [
    "Transfer 75 µL of each sample from the microplate to a new 96-well plate.",
    "Transfer 50 µl from the assay plate into a fresh plate.",
    "Transfer 100 µL of the mixture from each well to a new plate.",
])
def test_a_transfer_from_the_plate_to_a_new_plate_is_a_transfer(text):
    protocol = _protocol(f"Add 100 µL of sample to each well.\n{text}")
    assert isinstance(protocol.instrument[-1], TransferStep)


def test_repeat_for_tubes_is_tube_work():
    protocol = _protocol("Add 100 µL of sample to each well.\nAdd 160 µL of NaCl to tube 2.\n"
                         "Repeat this process for tubes 3 through 6.")
    dispenses = [s for s in protocol.instrument if isinstance(s, DispenseStep)]
    assert not any("tube" in s.reagent for s in dispenses)


@pytest.mark.parametrize("text, reagent", [
    ("Add blocking buffer (150 µl/well) with a multipipetter to the wells.", "blocking buffer"),
    ("Add 50 µl of substrate using a repeater pipette to each well.", "substrate"),
    ("Add 100 µL of TMB with the plate washer to all wells.", "TMB"),
])
def test_the_tool_that_dispenses_is_no_part_of_the_liquid(text, reagent):
    (step,) = _protocol(text).instrument
    assert step.reagent == reagent


@pytest.mark.parametrize("second", [
    "Coat in triplicate or quadruplicate.", "Add in duplicate.", "Pipette in triplicate.",
])
def test_a_replicate_fragment_is_never_a_reagent(second):
    protocol = _protocol(f"Add 100 µL of coating solution to each well. {second}")
    assert not any("plicate" in s.reagent for s in protocol.instrument
                   if isinstance(s, DispenseStep))


@pytest.mark.parametrize("text, seconds, celsius", [
    ("Add 100 µL of coating solution to each well, cover, and place at 4 °C overnight.",
     None, 4),
    ("Add 100 µl/well of blocking buffer, cover and place at 4°C for 4 hrs.", 14400, 4),
    ("Add 50 µL of cells to each well and put at 37 °C for 30 min.", 1800, 37),
])
def test_placing_the_plate_at_a_temperature_for_a_time_is_an_incubation(text, seconds, celsius):
    steps = _protocol(text).instrument
    assert [s.op for s in steps] == ["dispense", "incubate"]
    assert steps[1].temperature_c == celsius
    if seconds:
        assert steps[1].duration_s == seconds
