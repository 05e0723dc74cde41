"""Issue 13, robot run sheets: a line that opens with the instrument ("Left pipette:",
"Heater-Shaker:", "P300 multi:") and then states a volume, a liquid and wells is the step;
the instrument is context, never the liquid, the wash liquid or the subject of what follows.
Every sentence here is written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ShakeStep,
    StructuredProtocol,
    WashStep,
)
from plateflow.parse import parse_protocol
from plateflow.parse.verbs import clause_verb
from plateflow.parse.wells import explicit_wells

START = "1. Add 100 uL of sample to every well.\n2. Incubate 1 h at RT.\n"
COLUMNS = {f"{r}{c}" for r in "ABCDEFGH" for c in range(1, 13)}


def _parse(line: str) -> StructuredProtocol:
    return parse_protocol(START + "3. " + line + "\n4. Read absorbance at 450 nm.\n")


def _dispenses(protocol: StructuredProtocol) -> list[DispenseStep]:
    return [s for s in protocol.instrument if isinstance(s, DispenseStep)]


@pytest.mark.parametrize(("line", "liquid", "wells"), [
    ("Left pipette: 100 µL biotin conjugate (reservoir column 2) into columns 1-12.",
     "biotin conjugate", COLUMNS),
    ("Right pipette: 150 µL blocking buffer (trough 3) into B1-B6.", "blocking buffer",
     {f"B{c}" for c in range(1, 7)}),
    ("P300 multichannel: 75 µL streptavidin-HRP into columns 1 and 2.", "streptavidin-HRP",
     {f"{r}{c}" for r in "ABCDEFGH" for c in (1, 2)}),
    ("Left mount pipette: 80 µL TMB substrate (slot 2) into rows A-D of columns 1-6.",
     "TMB substrate", {f"{r}{c}" for r in "ABCD" for c in range(1, 7)}),
])
def test_an_instrument_line_with_volume_liquid_and_wells_is_a_dispense(line, liquid, wells):
    added = _dispenses(_parse(line))[1:]
    assert len(added) == 1, added
    step = added[0]
    assert step.reagent == liquid
    assert set(step.target) == wells
    assert not any("not read as a step" in w for w in _parse(line).warnings)


@pytest.mark.parametrize("line", [
    "Left pipette: 100 µL from each sample column of the source plate into columns 3-12.",
    "Left pipette: 50 µL from every sample well of plate 2 into columns 3-12.",
    "Multichannel: 100 µL from the sample tubes into columns 3-12.",
])
def test_a_liquid_named_by_its_source_wells_is_that_liquid(line):
    step = _dispenses(_parse(line))[1]
    assert "sample" in step.reagent.lower()


@pytest.mark.parametrize(("line", "seconds", "rpm", "celsius"), [
    ("Heater-Shaker: close latch, 25 °C, 500 rpm, 90 min.", 5400, 500, 25),
    ("Heater-shaker: engage the latch, then 37 °C, 400 rpm, 30 min.", 1800, 400, 37),
    ("Thermoshaker module: lock latch, 30 min at 30 °C, 600 rpm.", 1800, 600, 30),
])
def test_a_shaker_line_with_its_latch_is_a_shaken_incubation(line, seconds, rpm, celsius):
    waits = [s for s in _parse(line).instrument if isinstance(s, IncubateStep)]
    assert len(waits) == 2, waits
    step = waits[1]
    assert step.duration_s == seconds
    assert step.shake_rpm == rpm
    assert step.temperature_c == celsius


@pytest.mark.parametrize("line", [
    "Heater-Shaker: 300 rpm for 30 s, then open latch.",
    "Shaker module: 45 s at 800 rpm.",
    "Plate shaker: 600 rpm, 1 min.",
])
def test_a_shaker_line_with_only_speed_and_time_is_a_shake(line):
    steps = _parse(line).instrument
    assert sum(isinstance(s, ShakeStep) for s in steps) == 1, steps


@pytest.mark.parametrize("line", ["Stop shaking.", "Stop the shaker.", "Stop the heater-shaker."])
def test_stopping_a_motion_is_no_stop_solution(line):
    protocol = _parse("Heater-Shaker: 25 °C, 500 rpm, 60 min. " + line)
    assert len(_dispenses(protocol)) == 1, protocol.instrument


@pytest.mark.parametrize("line", [
    "Wash x4 with the left pipette, columns 1-12.",
    "Wash 3 times using the P300 multichannel.",
    "Wash the plate four times with the 8-channel pipette.",
])
def test_the_pipette_of_a_wash_is_no_wash_liquid(line):
    washes = [s for s in _parse(line).instrument if isinstance(s, WashStep)]
    assert washes, _parse(line).instrument
    assert "pipette" not in washes[0].reagent.lower()
    assert "p300" not in washes[0].reagent.lower()


@pytest.mark.parametrize("line", ["Left pipette: 100 µL X into A1.", "Left mount: P300.",
                                  "Left side: column 1."])
def test_left_as_a_side_is_no_verb(line):
    hit = clause_verb(line)
    assert hit is None or hit.lemma != "leave"


@pytest.mark.parametrize("line", [
    "Wash x4 with the left pipette, columns 1-12. Each cycle: aspirate the wells to the waste "
    "reservoir, then dispense 300 µL wash buffer.",
    "Wash 4 times. Every cycle: empty the wells into the trash trough, then add 300 µL PBST.",
    "Wash the plate 4 times. Each wash: aspirate to the waste reservoir (slot 6), then "
    "dispense 300 µL TBS-T (slot 5).",
])
def test_a_cycle_spelled_out_after_a_counted_wash_gives_its_volume(line):
    washes = [s for s in _parse(line).instrument if isinstance(s, WashStep)]
    assert len(washes) == 1, _parse(line).instrument
    assert washes[0].repeats == 4
    assert washes[0].volume_ul == 300


@pytest.mark.parametrize(("line", "liquid", "wells"), [
    ("P20 single-channel: 5 µL calibrator from tube rack A1 into A1.", "calibrator", {"A1"}),
    ("Right pipette - 100 µL diluent into B1-H1.", "diluent", {f"{r}1" for r in "BCDEFGH"}),
    ("Single-channel: 20 µL control serum from tube B2 into well H12.", "control serum",
     {"H12"}),
])
def test_the_source_tube_and_a_dashed_instrument_label_are_context(line, liquid, wells):
    step = _dispenses(_parse(line))[1]
    assert step.reagent == liquid
    assert set(step.target) == wells


@pytest.mark.parametrize(("text", "wells"), [
    ("pipette 5 µL into A1.", ["A1"]),
    ("add it to B12, then mix", ["B12"]),
    ("transfer to C3 of the plate", ["C3"]),
])
def test_a_single_well_after_into_or_to_is_named(text, wells):
    assert explicit_wells(text) == wells


@pytest.mark.parametrize("text", ["add to H2O", "dilute 1:10 to E1 buffer", "bind to D2 receptors"])
def test_a_well_like_word_that_goes_on_is_no_well(text):
    assert explicit_wells(text) == []


@pytest.mark.parametrize("line", ["Cover the deck window against light.",
                                  "Close the robot door to keep the plate dark.",
                                  "Cover the enclosure with foil."])
def test_covering_the_robot_is_no_lid_on_the_plate(line):
    protocol = _parse("Heater-Shaker: 25 °C, 15 min. " + line)
    assert not [s for s in protocol.instrument if s.op == "lid"]
    assert not any("lid step dropped" in w for w in protocol.warnings)


@pytest.mark.parametrize("heading", ["DECK", "Deck slots", "Robot configuration"])
def test_a_deck_listing_holds_no_steps(heading):
    text = (f"OT-2 run sheet: a diluent test\n\n{heading}\n"
            "Slot 2: 12-well reservoir 15 mL: col 1 diluent 10 mL\n\n"
            "RUN\n1. Add 100 uL diluent to all wells.\n2. Read at 450 nm.\n")
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["dispense", "read"]
    assert not any("not read as a step" in w for w in protocol.warnings)


@pytest.mark.parametrize(("line", "repeats", "volume"), [
    ("Plate washer: 3 x 300 µL PBST.", 3, 300),
    ("Washer: 4 cycles, 350 µL wash buffer.", 4, 350),
    ("Microplate washer: 5 x 250 µL TBS-T.", 5, 250),
])
def test_a_washer_line_is_a_wash(line, repeats, volume):
    washes = [s for s in _parse(line).instrument if isinstance(s, WashStep)]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(repeats, volume)]
    assert not _dispenses(_parse(line))[1:]
