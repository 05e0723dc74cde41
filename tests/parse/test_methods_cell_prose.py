"""Methods prose of a cell assay: its seeding, medium changes, continued waits, dissolving and
removals in the passive, each read as the plate work it tells (wordings of our own)."""

from __future__ import annotations

import pytest

from plateflow.parse.parser import parse_protocol
from plateflow.parse.quantities import find_temperatures
from plateflow.parse.sequence_words import strip_leading_adverbs

_AFTER = " Add 10 µL MTT to each well. Incubate 3 h at 37 °C. Read at 570 nm."


def _ops(text: str) -> list:
    return parse_protocol(text).instrument


@pytest.mark.parametrize("sentence", [
    "HepG2 cells were seeded into flat-bottom 96-well plates (8 × 10^3 cells per well in "
    "100 µL of DMEM) and allowed to attach overnight at 37 °C.",
    "Cells were seeded at 5,000 cells per well in 100 µL of medium into clear 96-well plates "
    "and left to adhere overnight at 37 °C.",
    "A549 cells were seeded in 100 µL complete medium per well (1 × 10^4 cells/well) and "
    "grown overnight at 37 °C in 5% CO2.",
])
def test_a_seeding_told_in_the_procedure_is_its_first_dispense(sentence: str) -> None:
    steps = _ops(sentence + _AFTER)
    assert steps[0].op == "dispense" and steps[0].volume_ul == 100
    assert "cell" in steps[0].reagent.lower()
    assert steps[1].op == "incubate" and steps[1].temperature_c == 37


@pytest.mark.parametrize("sentence", [
    "Cells were seeded at 5,000 cells per well in 100 µL medium the day before.",
    "HeLa cells were seeded yesterday in 100 µL of DMEM per well.",
    "Cells had previously been seeded at 10^4/well in 100 µL of medium.",
])
def test_a_seeding_dated_before_the_run_stays_the_plate_start(sentence: str) -> None:
    protocol = parse_protocol(sentence + " Remove the medium from each well." + _AFTER)
    assert protocol.instrument[0].op == "remove"
    assert protocol.plate_start and protocol.plate_start[0].volume_ul == 100


def test_a_seeding_under_a_preparation_heading_stays_the_plate_start() -> None:
    text = ("MTT viability read-out\n\nBefore you start\n"
            "- Cells were seeded at 8,000 cells/well in 100 µL of DMEM.\n\n"
            "Procedure\n1. Remove the medium from all wells.\n2. Add 10 µL MTT to each well.\n"
            "3. Incubate 3 h at 37 °C.\n4. Read at 570 nm.\n")
    protocol = parse_protocol(text)
    assert protocol.instrument[0].op == "remove"
    assert protocol.plate_start


@pytest.mark.parametrize(("sentence", "liquid"), [
    ("The medium was then removed and replaced with 100 µL of fresh medium containing the "
     "compound.", "fresh medium containing the compound"),
    ("Replace the medium with 100 µL of treatment medium.", "treatment medium"),
    ("The culture medium was aspirated and replaced with 100 µL of medium containing the drugs.",
     "medium containing the drugs"),
    ("The old medium was exchanged for 100 µL of serum-free medium.", "serum-free medium"),
])
def test_a_liquid_replaced_in_one_clause_goes_out_then_in(sentence: str, liquid: str) -> None:
    text = "Add 100 µL of cells to each well and incubate overnight at 37 °C. " + sentence
    steps = _ops(text)
    assert [s.op for s in steps[2:4]] == ["remove", "dispense"]
    assert steps[3].reagent == liquid and steps[3].volume_ul == 100


@pytest.mark.parametrize("sentence", [
    "The cells were incubated for a further 48 h.",
    "Incubate for another 30 min.",
    "Put the plate back in the incubator for 2 h.",
    "Add 20 µL of reagent to each well and continue incubating for 20 min.",
])
def test_a_continued_wait_keeps_the_last_temperature(sentence: str) -> None:
    steps = _ops("Add 100 µL of cells to each well. Incubate 1 h at 30 °C. " + sentence)
    assert [s.temperature_c for s in steps if s.op == "incubate"] == [30, 30]


def test_a_new_wait_without_a_temperature_is_left_as_said() -> None:
    steps = _ops("Add 100 µL sample to each well. Incubate 1 h at 37 °C. Wash 3 times. "
                 "Add 100 µL TMB to each well and incubate 15 min in the dark.")
    assert [s.temperature_c for s in steps if s.op == "incubate"] == [37, None]


@pytest.mark.parametrize("text", [
    "medium containing the drug at 0.1, 0.3, 1 and 3 µM, and incubate for 48 h",
    "at final concentrations of 0.1, 0.3, 1, 3, 10 and 30 µM",
    "the compound, 0.5, 1, 2 µM, for 24 h",
])
def test_a_list_of_numbers_is_no_bare_temperature(text: str) -> None:
    assert find_temperatures(text, bare_at=True) == []


@pytest.mark.parametrize(("text", "kept"), [
    ("back in the incubator, 37, overnight", 37),
    ("incubate at 37, 5% CO2, overnight", 37),
    ("incubate at 30 for 20 min", 30),
])
def test_a_bare_number_after_at_is_still_a_temperature(text: str, kept: float) -> None:
    assert [t.value for t in find_temperatures(text, bare_at=True)] == [kept]


@pytest.mark.parametrize(("text", "subject"), [
    ("Thereafter, 10 µL of MTT", "10 µL of MTT"),
    ("Then 50 µL of conjugate", "50 µL of conjugate"),
    ("Finally, the stop solution", "the stop solution"),
    ("First antibody", "First antibody"),
])
def test_sequence_words_are_no_part_of_a_subject(text: str, subject: str) -> None:
    assert strip_leading_adverbs(text) == subject


@pytest.mark.parametrize("sentence", [
    "The medium was carefully aspirated without disturbing the formazan crystals, which were "
    "then dissolved in 100 µL of DMSO per well.",
    "The medium was removed and the formazan crystals were dissolved in 100 µL DMSO per well.",
    "The medium was discarded. The formazan was solubilized with 100 µL of DMSO per well.",
])
def test_dissolving_in_the_passive_adds_the_liquid(sentence: str) -> None:
    steps = _ops("Add 10 µL MTT to each well. Incubate 3 h at 37 °C. " + sentence
                 + " Read at 570 nm.")
    assert [s.op for s in steps] == ["dispense", "incubate", "remove", "dispense", "read"]
    assert steps[3].reagent == "DMSO" and steps[3].volume_ul == 100


def test_dissolving_a_powder_in_the_passive_is_bench_work() -> None:
    steps = _ops("Add 10 µL MTT to each well. Incubate 3 h at 37 °C. "
                 "The MTT powder was dissolved in 10 mL PBS. Read at 570 nm.")
    assert [s.op for s in steps] == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("sentence", [
    "The medium was removed.", "The medium was then discarded.",
    "The supernatant was removed from each well.",
])
def test_a_passive_removal_is_a_step(sentence: str) -> None:
    steps = _ops("Add 10 µL MTT to each well. Incubate 3 h at 37 °C. " + sentence
                 + " Add 150 µL DMSO to each well.")
    assert [s.op for s in steps] == ["dispense", "incubate", "remove", "dispense"]


@pytest.mark.parametrize("sentence", [
    "After overnight attachment at 37 °C in a humidified atmosphere containing 5% CO2, the "
    "medium was aspirated.",
    "After 24 h adhesion at 37 °C, the medium was aspirated.",
    "Following overnight recovery at 37 °C, the medium was aspirated.",
])
def test_a_fronted_attachment_is_a_wait_before_the_main_clause(sentence: str) -> None:
    steps = _ops("Add 100 µL of cells to each well. " + sentence + _AFTER)
    assert [s.op for s in steps[:3]] == ["dispense", "incubate", "remove"]
    assert steps[1].temperature_c == 37


@pytest.mark.parametrize(("sentence", "liquid"), [
    ("Each of the 36 perimeter wells (rows A and H, columns 1 and 12) was filled with 200 µL "
     "of sterile PBS.", "sterile PBS"),
    ("Fill each of the 36 edge wells with 200 µL water.", "water"),
    ("All 36 outer wells were filled with 200 µL of PBS.", "PBS"),
])
def test_wells_filled_with_a_liquid_get_that_liquid(sentence: str, liquid: str) -> None:
    steps = _ops("Add 100 µL of cells to wells B2-G11. " + sentence)
    assert steps[1].reagent == liquid and steps[1].volume_ul == 200
    assert len(steps[1].target) == 36


@pytest.mark.parametrize("sentence", [
    "Add 100 µL DMSO per well; shake on an orbital shaker for 10 min in the dark.",
    "The formazan was dissolved in 100 µL DMSO per well on an orbital shaker for 10 min.",
    "Add 100 µL DMSO per well, then 5 min on the plate shaker.",
])
def test_a_short_shake_without_a_speed_before_the_read_is_a_shake(sentence: str) -> None:
    steps = _ops("Add 10 µL MTT to each well. Incubate 3 h at 37 °C. Remove the medium. "
                 + sentence + " Read at 570 nm.")
    assert [s.op for s in steps][-2:] == ["shake", "read"]


@pytest.mark.parametrize("sentence", [
    "Seed 100 µL of cells into the sample and control wells.",
    "Add 100 µL of cell suspension to the sample wells.",
    "Dispense 90 µL of HeLa cells into the control and sample wells.",
])
def test_cells_into_role_wells_come_from_one_suspension(sentence: str) -> None:
    """Cells seeded into the sample wells are one suspension from a reservoir, not each
    well's own sample from the layout."""
    step = parse_protocol("Assay\n" + sentence + " Read at 570 nm.").instrument[0]
    assert step.op == "dispense" and not step.from_layout
    assert "cell" in step.reagent.lower()
