"""Cell culture before the assay is no plate work of the assay (parse/prior_culture.py,
read_implicit.py, wells.py): a CO2 incubation told before the run's first liquid step on
cells seeded earlier is the culture, a reagent "warmed to 37 °C in the dark" is how the
liquid is kept, "the 40 min read" names a read, and "columns 1-12 and 23-24, rows A-H" is
the crossing of both column ranges with the rows."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.wells import GRIDS, line_wells

STEPS = "1. Add 10 µL of resazurin to each well.\n2. Read fluorescence at 560/590 nm.\n"


def ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("head", [
    "Cells: HeLa, seeded the day before at 5,000 cells/well in 50 µL medium.\n"
    "Treatment: 24 h at 37 °C, 5 % CO2, compound added by pin tool.\n",
    "Cells were plated yesterday, 10 000 per well in 90 µL.\n"
    "The compound exposure ran for 72 h at 37 °C in a humidified CO2 incubator.\n",
    "A549 cells were seeded previously (4,000 cells/well, 40 µL).\n"
    "Compound exposure 48 h, 37 °C, 5% CO₂ (humidified).\n",
])
def test_a_culture_incubation_before_the_first_liquid_step_is_manual(head):
    protocol = parse_protocol("Viability read-out\n\n" + head + STEPS)
    assert [s["op"] for s in to_bench(protocol)["instrument"]] == ["dispense", "read"]
    assert any("37 °C" in m.text for m in protocol.manual)


@pytest.mark.parametrize("tail", [
    "3. Return the plate to the incubator for 4 h (37 °C, 5 % CO2).\n",
    "3. Incubate 2 h at 37 °C, 5% CO2.\n",
    "3. Put the plate back in a humidified incubator at 37 °C for 3 h.\n",
])
def test_a_culture_incubation_after_the_runs_own_addition_stays(tail):
    text = ("Viability read-out\n\nCells were seeded the day before at 5,000 cells/well.\n"
            "1. Add 10 µL of resazurin to each well.\n" + tail
            + "4. Read fluorescence at 560/590 nm.\n")
    steps = ops(text)
    assert [s["op"] for s in steps] == ["dispense", "incubate", "read"]
    assert steps[1]["temperature_c"] == 37.0


def test_methods_prose_that_seeds_in_its_own_words_keeps_the_culture_wait():
    text = ("Methods\n\nCells were seeded into a black 96-well plate at 10^4 cells per well in "
            "80 µL; plates were incubated overnight at 37 °C in 5% CO2. Then 10 µL of resazurin "
            "was added to each well and fluorescence was read at 560/590 nm.\n")
    assert "incubate" in [s["op"] for s in ops(text)]


@pytest.mark.parametrize("line", [
    "Reagent: resazurin, used undiluted, warmed to 37 °C in the dark",
    "Substrate solution pre-warmed to 37 °C, kept in the dark",
    "Detection buffer, brought to room temperature, protected from light",
])
def test_a_liquid_brought_to_a_temperature_is_no_wait(line):
    text = ("Viability read-out\n\nCells were seeded the day before at 5,000 cells/well.\n"
            + line + "\n" + STEPS)
    assert [s["op"] for s in ops(text)] == ["dispense", "read"]


def test_the_plate_brought_to_a_temperature_still_waits():
    text = ("Viability read-out\n\nCells were seeded the day before at 5,000 cells/well.\n"
            "Plate pre-warmed to 37 °C in the dark\n" + STEPS)
    assert [s["op"] for s in ops(text)][0] == "incubate"


@pytest.mark.parametrize("note", [
    "Use the 40 min read for the fit.",
    "The 30-min reading is used for the curve.",
    "Report the 2 h time point only.",
])
def test_a_time_that_names_a_read_is_no_wait(note):
    text = ("Assay\n\n1. Add 10 µL of resazurin to each well.\n"
            "2. Kinetic fluorescence read at 560/590 nm, once every 10 min for 1 h.\n"
            + note + "\n")
    assert "incubate" not in [s["op"] for s in ops(text)]


@pytest.mark.parametrize(("where", "count"), [
    ("into columns 1-12 and 23-24, rows A-H", 8 * 14),
    ("into rows A-H of columns 1-12 and 23-24", 8 * 14),
    ("rows A-D and M-P, columns 3-5", 8 * 3),
    ("rows B-D, columns 2, 4 and 6", 3 * 3),
])
def test_several_ranges_of_one_kind_cross_the_other_kind(where, count):
    wells = line_wells(where, GRIDS[384])
    assert len(wells) == count
    assert all(w[0] in "ABCDEFGHMNOP" for w in wells)


def test_the_outer_ring_is_still_a_union():
    assert len(line_wells("rows A and H, columns 1 and 12", GRIDS[96])) == 36


CARD_STEPS = ("Readout\n 1  Add 20 µL of MTS reagent to each well.\n 2  Incubate 2 h at 37 °C.\n"
              " 3  Read at 490 nm.\n")


@pytest.mark.parametrize("head", [
    "Cells ........ HeLa, 5 000 cells/well in 90 µL, seeded the day before\n"
    "Exposure ..... 48 h at 37 °C, compounds added by pin tool\n",
    "Cells: A549, plated the previous day, 4000/well\n"
    "Incubation: 72 h at 37 °C after compound addition\n",
    "Cells: A431 cells seeded yesterday, 100 µL per well\n"
    "Treatment: overnight at 37 °C with the test compounds\n",
])
def test_hours_of_culture_before_the_first_liquid_step_are_background(head):
    steps = ops("CARD  Viability\n-----\n" + head + "\n" + CARD_STEPS)
    assert [s["op"] for s in steps] == ["dispense", "incubate", "read"]
    assert steps[2]["wavelength_nm"] == 490.0  # "A549", "A431" are cell lines, no reads


def test_a_short_wait_before_the_first_addition_stays_the_runs():
    steps = ops("Viability\n\nCells were seeded the day before at 10,000 cells/well.\n"
                "Let the plate equilibrate 30 min at room temperature.\n" + STEPS)
    assert [s["op"] for s in steps] == ["incubate", "dispense", "read"]


@pytest.mark.parametrize("head", [
    "Cells: HepG2, 2,500 cells/well in 40 µL (seeded day -1)\n",
    "Cells seeded on day −1 at 10 000 cells/well in 50 µL.\n",
    "HeLa cells seeded the night before at 5000/well in 90 µL.\n",
])
def test_cells_seeded_on_day_minus_one_start_the_plate(head):
    protocol = parse_protocol("Viability\n\n" + head
                              + "Exposure: 48 h at 37 °C, compounds added by pin tool.\n" + STEPS)
    assert protocol.plate_start and protocol.plate_start[0].how == "seeded"
    assert [s["op"] for s in to_bench(protocol)["instrument"]] == ["dispense", "read"]
