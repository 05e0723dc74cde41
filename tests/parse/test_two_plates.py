"""A preparation plate kept apart from the assay plate (issue 13, "what is plate work").

Work done in a dilution / preparation / pre-incubation plate is manual preparation; the
move of its mixtures into the assay plate is the assay plate's dispense.  A plate that is
washed or read is the assay plate, whatever else the text does with a second plate.
"""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, TransferStep, WashStep
from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.plates import capital_names, mentions


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


ROLE_WORDS = """\
1. Add 90 µL of diluent to wells A2-A12 of the dilution plate.
2. Add 100 µL of standard to well A1 of the dilution plate; move 10 µL from A1 to A2.
3. Continue the transfer down to A12.
4. Transfer 50 µL of each dilution from the dilution plate into row A of the coated plate.
5. Incubate the coated plate for 1 h at 37 °C.
6. Wash 3 times with 300 µL wash buffer.
7. Add 100 µL TMB to each well and read at 450 nm.
"""

BRANDS = """\
Steps
1. Pipette 60 µL of sample buffer into column 1 of the Falcon 96 well plate.
2. Pipette 60 µL of conjugate into column 2 of the Falcon plate and mix 3 times.
3. Leave the Falcon 96 well plate at 37 °C for 20 minutes.
4. Aspirate 120 µL from column 2 on the Falcon plate and dispense 50 µL into \
columns 3 and 4 on the Nunc plate.
5. Incubate the Nunc plate for 30 minutes at room temperature.
6. Wash all wells of the Nunc plate 4 times with 250 µL wash buffer.
7. Add 100 µL substrate to all wells and read at 405 nm.
"""

PREINCUBATION = """\
Prepare the mixtures in a pre-incubation plate: put 55 µL of each serum into the wells of the
pre-incubation plate, add 55 µL of HRP-tracer to the same wells and leave 30 min at room
temperature. Then move 100 µL of the mixtures from the pre-incubation plate to the ELISA plate.
Incubate the ELISA plate 1 h at 37 °C. Wash the ELISA plate five times with 300 µL PBS-T.
Add 100 µL of TMB, wait 15 min, add 50 µL of stop solution and read the absorbance at 450 nm.
"""


@pytest.mark.parametrize("text, liquid, volume", [
    (ROLE_WORDS, "dilution", 50.0),
    (BRANDS, "falcon plate contents", 50.0),
    (PREINCUBATION, "mixtures", 100.0),
])
def test_the_preparation_plates_work_is_manual_and_its_move_is_the_first_dispense(
        text, liquid, volume):
    protocol = parse_protocol(text)
    steps = protocol.instrument
    first = steps[0]
    assert isinstance(first, DispenseStep), steps
    assert liquid in first.reagent.lower() and first.volume_ul == volume
    assert first.from_layout  # each well its own mixture, not one trough
    assert not any(isinstance(s, TransferStep) for s in steps)  # the series stays in its plate
    assert any(isinstance(s, WashStep) for s in steps)
    # the preparation is listed, not dropped
    assert any("dilution" in m.text.lower() or "falcon" in m.text.lower()
               or "pre-incubation" in m.text.lower() for m in protocol.manual)


def test_the_assay_plates_own_steps_stay_in_order():
    ops = [s["op"] for s in _ops(BRANDS)]
    assert ops == ["dispense", "incubate", "wash", "dispense", "read"]
    first = _ops(BRANDS)[0]
    assert set(first["wells"]) == {f"{r}{c}" for r in "ABCDEFGH" for c in (3, 4)}


def test_a_second_plate_that_only_receives_the_final_liquid_changes_nothing():
    # the washed plate is the assay plate: its supernatant moved to a read plate is a transfer
    text = """\
1. Add 100 µL of sample to each well of the working plate.
2. Incubate 1 h at room temperature.
3. Wash the working plate 3 times with 250 µL wash buffer.
4. Add 100 µL of TMB and incubate 10 min.
5. Add 50 µL of stop solution.
6. Transfer 100 µL of the supernatant from each well to the Corning read plate.
7. Read at 450 nm.
"""
    ops = [s["op"] for s in _ops(text)]
    assert ops[0] == "dispense" and "wash" in ops
    assert ops.count("dispense") == 3


def test_a_dilution_plate_that_hands_nothing_on_is_no_second_plate():
    text = """\
- Add samples at 50 µL/well. A dilution plate can be made with 45 µL buffer + 5 µL sample.
- Incubate at room temperature for 2 hours.
- Wash the plate 4 times with 300 µL wash buffer.
- Add 100 µL of substrate per well and read at 450 nm.
"""
    ops = [s["op"] for s in _ops(text)]
    assert ops[:3] == ["dispense", "incubate", "wash"]


@pytest.mark.parametrize("text, key", [
    ("transfer 50 µL into the Costar 96 well strip plate", "name:costar"),
    ("in a 96-well polypropylene plate", "role:polypropylene"),
    ("from the intermediate plate", "role:intermediate"),
    ("to the ELISA plate", "role:elisa"),
    ("in the deep-well block", "role:block"),
    ("on the same plate", "same"),
    ("Invert plate and tap", ""),
    ("Block the plate with 200 µL", ""),
])
def test_plate_words(text, key):
    found = [m for m in mentions(text)]
    if text.startswith("Block"):
        assert [m.key for m in found] == [""]  # the verb is no plate; "the plate" is one
        return
    assert found and found[-1].key == key


def test_plate_reader_is_no_plate_and_names_carry_over_case():
    assert mentions("read on the plate reader at 450 nm") == []
    names = capital_names(["Add 10 µL to the Greiner 96 well plate"])
    assert [m.key for m in mentions("into the greiner plate", names)] == ["name:greiner"]


def test_a_deep_well_block_is_a_preparation_plate_too():
    text = ("1. Add 200 µL of diluent to column 1 of the deep-well block and serially dilute "
            "the standard down the column.\n"
            "2. Transfer 50 µL from each well of the deep-well block into the matching wells "
            "of the assay plate.\n3. Incubate 1 h at room temperature.\n"
            "4. Wash the assay plate 3 times with 300 µL wash buffer.\n5. Read at 450 nm.\n")
    protocol = parse_protocol(text)
    first = protocol.instrument[0]
    assert isinstance(first, DispenseStep) and first.reagent == "deep-well block contents"
    assert first.volume_ul == 50 and first.from_layout
    assert [m.span.line for m in protocol.manual] == [1]
