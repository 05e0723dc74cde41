"""A second plate in a heat step (issue 13, "a second plate is kept apart from the assay
plate"; blind set 17): the reaction runs in a PCR / reaction plate and an aliquot of each well
goes to a plate that is only read.  The reaction plate's additions and waits are the run's
steps; the move is the read plate's dispense of each well's mixture (never an in-plate
transfer).  A plate named as a preparation plate (dilution, sample ...) stays preparation.
Also: a robot part named with its volume is a subject ("The Flex 8-Channel 1000 µL pipette
adds ..."), a checklist's "[ ] 6." items are items, and a plate heated or kept at a
temperature for a time waits."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.segment import segment
from plateflow.parse.verbs import clause_verb


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


PCR_TO_READ = """\
Reducing sugar assay
1. Pipette 40 µL of each standard and sample into the PCR plate.
2. Add 40 µL of DNS reagent to each loaded well and seal the plate.
3. Heat in the thermocycler at 98 °C for 10 min.
4. Keep at 10 °C for 3 min.
5. Transfer 60 µL from each well into the matching wells of a flat-bottom read plate.
6. Read the absorbance at 540 nm.
"""

REACTION_TO_MEASUREMENT = """\
Enzyme kinetics, end point
Fill the reaction plate: 20 µL of enzyme dilution per well, then 80 µL of substrate buffer.
Incubate the reaction plate for 30 minutes at 50 °C in the oven.
Move 50 µL of each well into the corresponding wells of a clear measurement plate.
Measure the absorbance at 405 nm.
"""

BRAND_TO_BRAND = """\
Colour reaction
1. Dispense 25 µL of each sample into the Eppendorf twin.tec plate.
2. Add 75 µL of the colour reagent to every well of the Eppendorf plate.
3. Heat the plate at 65 °C for 15 min, then leave it at room temperature for 5 min.
4. Transfer 80 µL of every well to the same position of the Corning plate.
5. Read the Corning plate at 490 nm.
"""


@pytest.mark.parametrize("text, waits", [
    (PCR_TO_READ, [(600.0, 98.0), (180.0, 10.0)]),
    (REACTION_TO_MEASUREMENT, [(1800.0, 50.0)]),
    (BRAND_TO_BRAND, [(900.0, 65.0), (300.0, "rt")]),
])
def test_the_reaction_plates_work_is_the_run_and_its_move_a_dispense(text, waits) -> None:
    ops = _ops(text)
    assert "transfer" not in [s["op"] for s in ops]
    found = [(s["duration_s"], s["temperature_c"]) for s in ops if s["op"] == "incubate"]
    assert len(found) == len(waits)
    for (seconds, temp), (want_s, want_t) in zip(found, waits, strict=True):
        assert seconds == want_s
        assert (18 <= temp <= 25) if want_t == "rt" else temp == want_t
    dispenses = [s for s in ops if s["op"] == "dispense"]
    assert len(dispenses) == 3 and "mixture" in dispenses[-1]["reagent"]
    assert ops[-1]["op"] == "read" and ops[-2] == dispenses[-1]
    moved = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)][-1]
    assert moved.from_layout  # each well's own mixture, not one trough


def test_a_dilution_plate_read_at_once_stays_preparation() -> None:
    text = ("Dye curve\n1. Add 100 µL of dye to column 1 of the dilution plate and 50 µL of "
            "water to columns 2-12 of the dilution plate.\n2. Serially dilute 50 µL across the "
            "dilution plate.\n3. Transfer 40 µL from each well of the dilution plate into the "
            "black plate.\n4. Read the fluorescence at 485/520 nm.\n")
    ops = _ops(text)
    assert [s["op"] for s in ops] == ["dispense", "read"]
    assert "dilution plate" in ops[0]["reagent"]


@pytest.mark.parametrize("text, verb", [
    ("The Flex 8-Channel 1000 µL pipette adds 150 µL of reagent to columns 1-4.", "add"),
    ("The P300 GEN2 single-channel pipette then dispenses 50 µL into A1.", "dispense"),
    ("The left 20 µL pipette (P20) transfers 5 µL from A1 to B1.", "transfer"),
    ("The OT-2 multi-channel pipettor aspirates 100 µL from each well.", "aspirate"),
])
def test_a_robot_part_with_its_volume_is_a_subject(text: str, verb: str) -> None:
    hit = clause_verb(text)
    assert hit is not None and hit.lemma == verb and hit.form == "subject"


def test_a_robot_part_adds_to_columns() -> None:
    text = ("Run steps\n1. The Flex 8-Channel 1000 µL pipette adds 150 µL of reagent from the "
            "reservoir to columns 1-4 of the plate.\n2. The Flex 1-Channel 50 µL pipette adds "
            "10 µL of sample to columns 5-6, then, with fresh tips, to columns 7-8.\n"
            "3. The reader reads absorbance at 562 nm.\n")
    ops = _ops(text)
    assert [s["op"] for s in ops] == ["dispense", "dispense", "read"]
    assert ops[0]["volume_ul"] == 150.0 and len(ops[0]["wells"]) == 32
    assert ops[1]["volume_ul"] == 10.0 and len(ops[1]["wells"]) == 32
    assert {"A5", "H8"} <= set(ops[1]["wells"])


def test_a_move_to_two_destinations_out_of_a_sample_plate() -> None:
    text = ("Deck\n- Slot 2: sample plate (96-well PCR plate)\n\nSteps\n1. Transfer 20 µL from "
            "columns 1-2 of the sample plate to columns 1-2 of the assay plate, then, with "
            "fresh tips, to columns 3-4 of the assay plate.\n2. Add 180 µL of reagent to "
            "columns 1-4 of the assay plate.\n3. Incubate the assay plate at 37 °C for 20 min.\n"
            "4. Read the assay plate at 562 nm.\n")
    ops = _ops(text)
    assert ops[0]["op"] == "dispense" and "sample plate" in ops[0]["reagent"]
    assert len(ops[0]["wells"]) == 32


@pytest.mark.parametrize("line, text", [
    ("[ ] 3. Add 50 µL of buffer to each well", "Add 50 µL of buffer to each well"),
    ("[x] Wash 3 times with 300 µL", "Wash 3 times with 300 µL"),
    ("  [ ] 12) Read at 450 nm", "Read at 450 nm"),
])
def test_a_checklist_line_is_an_item(line: str, text: str) -> None:
    sentences = segment(f"Run sheet\n\n{line}\n[ ] 13. Incubate 5 min\n").sentences[-2:]
    assert [s.raw for s in sentences] == [text, "Incubate 5 min"]
    assert [s.kind for s in sentences] == ["list", "list"]


@pytest.mark.parametrize("sentence, seconds, temp", [
    ("Heat in the thermocycler at 95 °C for 5 min.", 300.0, 95.0),
    ("Heat the plate at 70 °C for 20 minutes.", 1200.0, 70.0),
    ("Then keep at 4 °C for 2 min.", 120.0, 4.0),
    ("Heat on the heating block for 8 min at 90 °C.", 480.0, 90.0),
])
def test_the_plate_heated_or_kept_waits(sentence: str, seconds: float, temp: float) -> None:
    ops = _ops(f"Add 50 µL of sample to each well.\n{sentence}\nRead at 540 nm.\n")
    assert [s["op"] for s in ops] == ["dispense", "incubate", "read"]
    assert ops[1]["duration_s"] == seconds and ops[1]["temperature_c"] == temp


@pytest.mark.parametrize("sentence", [
    "Heat the tubes at 95 °C for 5 min.",
    "Keep the buffer bottle at 4 °C for 10 min.",
    "Keep on ice for 5 min.",
])
def test_tubes_heated_or_kept_are_bench_work(sentence: str) -> None:
    ops = _ops(f"Add 50 µL of sample to each well.\n{sentence}\nRead at 540 nm.\n")
    assert [s["op"] for s in ops] == ["dispense", "read"]


FRESH_TARGET = """\
Thermal assay
1. Add 30 µL of sample and 30 µL of reagent to the wells of the PCR plate.
2. Heat in the thermocycler at 90 °C for 4 min.
3. Transfer 50 µL of each well into a fresh flat-bottom 96-well plate.
4. Read the absorbance at 520 nm.
"""


def test_a_fresh_plate_that_is_only_read_takes_the_reaction_mixture() -> None:
    ops = _ops(FRESH_TARGET)
    assert [s["op"] for s in ops] == ["dispense", "dispense", "incubate", "dispense", "read"]
    assert ops[3]["volume_ul"] == 50.0


@pytest.mark.parametrize("sentence, op", [
    ("The P300 multi-channel pipette then removes 100 µL of supernatant from column 3.",
     "remove"),
    ("The left P20 single-channel pipette next adds 5 µL of sample to A1.", "dispense"),
    ("The Flex 1-Channel 50 µL pipette then dispenses 20 µL of buffer to well B2.", "dispense"),
])
def test_no_clause_ends_inside_a_robot_subject(sentence: str, op: str) -> None:
    ops = _ops(f"1. Add 100 µL of diluent to each well.\n2. {sentence}\n3. Read at 450 nm.\n")
    assert [s["op"] for s in ops] == ["dispense", op, "read"]


def test_a_tube_pre_mix_moved_into_the_assay_plate() -> None:
    text = ("1. In microcentrifuge tubes, mix 60 µL of each serum with 60 µL of the tracer.\n"
            "2. Incubate the tubes for 30 min at room temperature.\n"
            "3. Transfer 100 µL of each mixture to the coated wells.\n"
            "4. Incubate the plate 1 h at 37 °C.\n5. Wash 3 times with 300 µL PBS-T.\n"
            "6. Read at 450 nm.\n")
    ops = _ops(text)
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "read"]
    assert ops[0]["volume_ul"] == 100.0 and ops[1]["duration_s"] == 3600.0


@pytest.mark.parametrize("sentence, op", [
    ("With fresh tips for each column, the P300 multi-channel dispenses 80 µL of dye into "
     "columns 1-2.", "dispense"),
    ("Once the latch is open, the robot adds 20 µL of substrate to column 1.", "dispense"),
    ("Using one tip per well, the Flex 1-Channel 50 µL pipette removes 40 µL from A1.",
     "remove"),
])
def test_a_fronted_phrase_before_a_robot_subject(sentence: str, op: str) -> None:
    ops = _ops(f"1. Add 100 µL of diluent to each well.\n2. {sentence}\n3. Read at 450 nm.\n")
    assert [s["op"] for s in ops] == ["dispense", op, "read"]
