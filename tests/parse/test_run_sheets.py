"""Robot run sheets and worklists: the deck map names what each trough and rack holds, a
washer's program is a wash, "absorbance 450 nm, reference 570 nm" is a read.

Before these rules such texts compiled with their washes missing (no step, no warning) and
with robot parts ("Head96", "MCA96") or a preparation's buffer as the liquids.  Texts written
for these tests, in several vendors' styles."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep, WashStep
from plateflow.parse import parse_protocol


def _steps(text: str) -> list:
    return parse_protocol(text).instrument


@pytest.mark.parametrize("deck", [
    # one entry per line, under a heading the reader skips ("Deck", "Reagents")
    "Deck\n  trough 1 = Sample Diluent (30 ml)\n  trough 2 = Detection Antibody (15 ml)\n",
    "Reagents\n  Trough 1: Sample Diluent (30 ml)\n  Trough 2: Detection Antibody\n",
    # two entries on one line, as a carrier layout prints them
    "Carrier layout:\n  trough 1 = Sample Diluent (25 ml)      trough 2 = Detection Antibody "
    "(15 ml)\n",
    "Deck:\nReservoir 1 = Sample Diluent; Reservoir 2 = Detection Antibody\n",
])
def test_the_deck_map_names_the_liquid_drawn_from_each_trough(deck: str) -> None:
    text = "IL-6 ELISA run sheet\n\n" + deck + (
        "\nProcedure\n1. Aspirate 50 ul from trough 1, dispense to A1-H12\n"
        "2. Head96: aspirate 100 ul from trough 2, dispense to A1-H12\n")
    text = text.replace("from trough", "from reservoir") if "Reservoir" in deck \
        else text
    reagents = [s.reagent for s in _steps(text) if isinstance(s, DispenseStep)]
    assert reagents == ["Sample Diluent", "Detection Antibody"]


@pytest.mark.parametrize("line, repeats, volume", [
    ('Gripper: plate to washer, run wash program "W3x300" (3 cycles, 300 ul/well).', 3, 300),
    ("Start the plate washer program WASH4 (4 x 350 uL).", 4, 350),
    ('Washer: program "W4x300" (4 x 300 ul).', 4, 300),
    ("Run the washer protocol (5 cycles of 300 uL PBST).", 5, 300),
    ("Execute washer program 12 (3 x 300 uL).", 3, 300),
])
def test_a_washers_program_is_a_wash(line: str, repeats: int, volume: int) -> None:
    text = ("Procedure\n1. Add 100 uL of sample to each well.\n2. Incubate 1 h at RT.\n"
            f"3. {line}\n4. Add 100 uL of TMB to each well.\n")
    washes = [s for s in _steps(text) if isinstance(s, WashStep)]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(repeats, volume)]


def test_a_program_named_again_runs_the_same_wash() -> None:
    text = ("Script\n01 Aspirate 50 ul from trough 1, dispense to A1-H12\n"
            '02 RoMa: plate to washer, run wash program "W4x300" (4 cycles, 300 ul/well)\n'
            "03 Aspirate 100 ul from trough 2, dispense to A1-H12\n"
            '04 Washer program "W4x300"\n05 Aspirate 100 ul from trough 3, dispense to A1-H12\n')
    washes = [s for s in _steps(text) if isinstance(s, WashStep)]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(4, 300), (4, 300)]


@pytest.mark.parametrize("line, wave, reference", [
    ("RoMa: plate to Infinite reader; absorbance 450 nm, reference 570 nm, 25 flashes", 450, 570),
    ("Absorbance 450 nm, reference 620 nm", 450, 620),
    ("OD 405 nm with 490 nm as reference.", 405, 490),
])
def test_a_wavelength_with_its_reference_is_a_read(line: str, wave: int, reference: int) -> None:
    text = f"Procedure\n1. Add 100 uL of TMB to each well.\n2. Incubate 15 min.\n3. {line}\n"
    reads = [s for s in _steps(text) if isinstance(s, ReadStep)]
    assert [(r.wavelength_nm, r.reference_nm) for r in reads] == [(wave, [reference])]


def test_a_reference_alone_is_still_the_reference_of_the_read_before() -> None:
    text = ("Procedure\n1. Add 100 uL TMB to each well.\n2. Read at 450 nm.\n"
            "3. Set the wavelength correction to 540 nm.\n")
    reads = [s for s in _steps(text) if isinstance(s, ReadStep)]
    assert [(r.wavelength_nm, r.reference_nm) for r in reads] == [(450, [540])]


@pytest.mark.parametrize("heading", ["Procedure", "Assay procedure:", "Protocol", "Steps"])
def test_a_procedure_heading_after_a_map_line_is_no_part_of_it(heading: str) -> None:
    text = (f"Reagents\n  Trough 1: BCA working reagent (25 ml)\n  Trough 2: Diluent (10 ml)\n"
            f"{heading}\n1. Aspirate 200 ul from trough 1, dispense to A1-H12\n"
            "2. Incubate 30 min at 37 C\n3. Read absorbance at 562 nm\n")
    steps = _steps(text)
    assert [type(s).__name__ for s in steps] == ["DispenseStep", "IncubateStep", "ReadStep"]
    assert steps[0].reagent == "BCA working reagent"


def test_standards_and_samples_drawn_from_racks() -> None:
    text = ("Carrier layout:\n  trough 1 = Conjugate (15 ml)\n"
            "  tube rack 1 = calibrators CAL1-CAL7 (pos 1-8); tube racks 2-5 = samples\n\n"
            "Script\n01 Aspirate 50 ul from tube rack 1 pos 1-8, dispense to A1-H2\n"
            "02 Aspirate 50 ul from sample racks 2-5, dispense to A3-H12\n"
            "03 Aspirate 100 ul from trough 1, dispense to A1-H12\n")
    reagents = [s.reagent for s in _steps(text) if isinstance(s, DispenseStep)]
    assert reagents[0].startswith("calibrators") and reagents[1] == "samples"
    assert reagents[2] == "Conjugate"


@pytest.mark.parametrize("sentence, liquid", [
    ("Start the reaction with 5 uL of substrate.", "substrate"),
    ("Start the reaction by the addition of 20 uL of NADH.", "NADH"),
    ("Initiate the colour reaction with 100 uL TMB per well.", "TMB"),
])
def test_the_liquid_that_starts_the_reaction_is_added(sentence: str, liquid: str) -> None:
    steps = _steps(f"Procedure\n1. Add 20 uL of enzyme to each well.\n2. {sentence}\n")
    assert isinstance(steps[1], DispenseStep) and steps[1].reagent == liquid
