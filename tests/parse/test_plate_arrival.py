"""A booking note's parts: a plate that arrives holding a volume ("Plate arrives with 100 µL
medium per well") starts the run with it, no addition; a "Reader settings:" line is the
settings of the read a step gives, no read of its own; "spike 10 µL of X into wells ..." adds
X."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.plate_start import read_start
from plateflow.parse.read_settings import is_settings_label

_STEPS = "\nSteps:\n 1) Add 50 µL of lysis reagent to every well.\n 2) Read luminescence.\n"


@pytest.mark.parametrize("line, volume", [
    ("Plate arrives with 100 uL medium per well.", 100),
    ("The plates come with 80 µL of cells in each well.", 80),
    ("Each plate is delivered with about 150 µl of culture medium per well.", 150),
])
def test_a_plate_that_arrives_with_a_volume_starts_with_it(line: str, volume: int) -> None:
    start = read_start(line)
    assert start is not None and start.volume_ul == volume
    protocol = parse_protocol("Before the visit:\n - " + line + "\n" + _STEPS)
    assert [s["op"] for s in to_bench(protocol)["instrument"]] == ["dispense", "read"]
    assert protocol.plate_start and protocol.plate_start[0].volume_ul == volume


def test_a_kit_that_comes_with_a_plate_is_no_start() -> None:
    assert read_start("The kit comes with a plate; add 100 µL of sample per well.") is None


@pytest.mark.parametrize("line", [
    "Reader settings requested: luminescence, integration 0.5 s/well, plate read top.",
    "Instrument settings (GloMax): luminescence, 1 s integration, read from the top.",
    "Settings requested: absorbance, read 450 nm, 10 flashes.",
])
def test_a_settings_line_is_no_read(line: str) -> None:
    assert is_settings_label(line)
    text = ("Booking note\n\nAdd 100 µL of cells to each well.\n" + line +
            "\nThen add 50 µL of lysis reagent to every well.\nRead luminescence.\n")
    ops = [s["op"] for s in to_bench(parse_protocol(text))["instrument"]]
    assert ops == ["dispense", "dispense", "read"]


def test_a_step_that_names_settings_is_still_a_step() -> None:
    assert not is_settings_label("Read luminescence with the settings above.")
    assert not is_settings_label("Set the reader: luminescence, 1 s.")


@pytest.mark.parametrize("sentence, volume, wells", [
    ("Spike 10 uL of 1 uM ATP standard into wells G11, G12, H11 and H12.", 10,
     ["G11", "G12", "H11", "H12"]),
    ("Spike 5 µL of the positive control into wells A1-A3.", 5, ["A1", "A2", "A3"]),
    ("Then spike 2 µl recombinant protein into well H12.", 2, ["H12"]),
])
def test_spike_adds_its_liquid(sentence: str, volume: int, wells: list[str]) -> None:
    text = "Add 50 µL of sample to each well.\n" + sentence + "\nRead at 450 nm.\n"
    step = to_bench(parse_protocol(text))["instrument"][1]
    assert (step["op"], step["volume_ul"], step["wells"]) == ("dispense", volume, wells)
    assert not step["reagent"].lower().startswith("spike")
