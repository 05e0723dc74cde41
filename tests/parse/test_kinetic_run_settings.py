"""A kinetic read told as the reader's settings (parse/read_shake.py, read_liquids.py,
wells.py): the reader's "5 s shake before the first reading" is a shake in front of the
read (no wait, no descriptive "before"), "return the plate and start the kinetic run: 405
nm ..." is the read, not a wait, and liquids that carry their wells in brackets go to
those wells."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.wells import GRIDS, bracketed_wells

HEAD = "Kinetic assay\n\n1. Add 100 µL of sample to each well.\n"


def ops(line: str) -> list[dict]:
    return to_bench(parse_protocol(HEAD + line + "\n"))["instrument"][1:]


@pytest.mark.parametrize(("line", "seconds"), [
    ("2. Read absorbance at 405 nm (5 s shake before the first reading).", 5.0),
    ("2. Read at 450 nm after shaking 5 s in the reader.", 5.0),
    ("2. Kinetic read at 405 nm every 2 min, with a 10 s orbital shake before the first read.",
     10.0),
    ("2. Start the kinetic run: 405 nm, a reading every 2 min, 5 s shake before the first "
     "reading, 37 °C.", 5.0),
    ("2. Begin the kinetic measurement at once: absorbance 405 nm, one read every 30 s, shake "
     "3 s at 300 rpm before the first read.", 3.0),
])
def test_the_readers_shake_before_the_read_is_a_shake_in_front_of_it(line, seconds):
    steps = ops(line)
    assert [s["op"] for s in steps] == ["shake", "read"]
    assert steps[0]["duration_s"] == seconds
    assert steps[1]["wavelength_nm"] in (405.0, 450.0)


@pytest.mark.parametrize("line", [
    "2. Return the plate and start the kinetic run at once: absorbance 405 nm, one reading "
    "every 2 min, plate at 37 °C, run time 100 min.",
    "2. Put the plate back and start the read: 450 nm, every 5 min for 30 min, 37 °C.",
    "2. Place the plate in the holder and start the measurement at 405 nm (37 °C, 60 min).",
])
def test_a_placed_plate_whose_run_is_started_is_read_not_left_to_wait(line):
    assert [s["op"] for s in ops(line)] == ["read"]


def test_a_wait_before_the_read_stays_a_wait():
    steps = ops("2. Leave the plate 10 min at 37 °C before reading.\n3. Read at 405 nm.")
    assert [s["op"] for s in steps] == ["incubate", "read"]


@pytest.mark.parametrize(("text", "count"), [
    ("100 µL of each standard (A1-E2, duplicates), of water (blank, F1-F2) and of each "
     "sample (A3-D4) into the wells as mapped", 20),
    ("50 µL standards (A1-B6) and samples (C1-H6) into the plate", 48),
    ("50 µL of the blank (wells H11-H12) to its wells", 2),
])
def test_liquids_with_their_wells_in_brackets_go_to_those_wells(text, count):
    assert len(bracketed_wells(text, GRIDS[96])) == count
    step = to_bench(parse_protocol(f"Assay\n\n1. Add {text}.\n2. Incubate 1 h.\n"))[
        "instrument"][0]
    assert len(step["wells"]) == count


@pytest.mark.parametrize("text", [
    "50 µL of sample to each well (see A1-A3 in the map above)",
    "50 µL of conjugate (1:100) to each well",
    "100 µL of TMB (room temperature)",
])
def test_a_bracket_that_only_mentions_wells_names_no_target(text):
    assert bracketed_wells(text, GRIDS[96]) == []


@pytest.mark.parametrize("line", [
    "2. Record the absorbance at 405 nm in kinetic mode; shake 5 s before each reading.",
    "2. Read at 405 nm in kinetic mode; shake 5 s before each reading.",
    "2. Read at 405 nm; shake the plate 5 s before the first read.",
])
def test_a_shake_said_after_the_read_still_goes_before_it(line):
    steps = [s for s in ops(line) if s["op"] != "incubate"]
    assert [s["op"] for s in steps] == ["shake", "read"]
    assert steps[0]["duration_s"] == 5.0


@pytest.mark.parametrize("line", [
    "2. The reader injector dispenses 50 µL of chromogenic substrate into each well.",
    "2. The reader's injector adds 50 µL of LAL reagent to every well.",
    "2. Injector 1 delivers 50 µL of LAL reagent to each well.",
])
def test_the_readers_injector_dispenses(line):
    steps = ops(line + "\n3. Read at 405 nm.")
    assert [s["op"] for s in steps] == ["dispense", "read"]
    assert steps[0]["volume_ul"] == 50.0
    assert "inject" not in steps[0]["reagent"].lower()


@pytest.mark.parametrize("line", [
    "2. Place the plate in the reader and pre-incubate for 10 min at 37 °C.",
    "2. Put the plate into the reader and pre-incubate it for 10 min at 37 °C.",
    "2. Preincubate 10 min at 37 °C in the reader.",
])
def test_a_pre_incubation_in_the_reader_is_a_wait_before_the_reagent(line):
    steps = ops(line + "\n3. Add 100 µL of LAL reagent to each well.\n4. Read at 405 nm.")
    assert [s["op"] for s in steps] == ["incubate", "dispense", "read"]
    assert (steps[0]["duration_s"], steps[0]["temperature_c"]) == (600.0, 37.0)


@pytest.mark.parametrize("spin", [
    "Centrifuge 1 min, 1000 x g.", "Spin at 200 x g for 1 min.", "Centrifuge briefly at 500 x g.",
])
def test_a_bare_spin_after_plate_work_keeps_the_next_wait_on_the_plate(spin):
    steps = ops(f"2. {spin} Pre-incubate 15 min at RT.\n3. Add 5 µL of substrate to all wells.")
    assert [s["op"] for s in steps] == ["incubate", "dispense"]
    assert steps[0]["duration_s"] == 900.0


@pytest.mark.parametrize(("text", "count"), [
    ("100 µL of standards (columns 1-2), samples (columns 3-10) and blanks (column 11) into "
     "the plate", 88),
    ("50 µL of each standard (rows A-B) and sample (rows C-D) to the wells", 48),
    ("20 µL of blank (column 12, as mapped) to its wells", 8),
])
def test_bracketed_rows_and_columns_are_the_liquids_wells(text, count):
    assert len(bracketed_wells(text, GRIDS[96])) == count


def test_a_bracketed_note_that_only_mentions_a_column_names_no_target():
    assert bracketed_wells("50 µL of conjugate (1:100, column 1 is the blank) to each well",
                           GRIDS[96]) == []


@pytest.mark.parametrize("line", [
    "2. Fluorescence read (560/590 nm), one read every 10 min for 1 h, the plate staying in "
    "the reader.",
    "2. Read at 405 nm every 5 min for 30 min; the plate remains in the reader at 37 °C.",
    "2. Read at 450 nm every 10 min for 40 min, plate kept in the reader.",
])
def test_reads_with_the_plate_left_in_the_reader_are_one_kinetic_read(line):
    reads = [s for s in ops(line) if s["op"] == "read"]
    assert len(reads) == 1


def test_reads_taken_out_of_the_reader_stay_a_cycle():
    assert len([s for s in ops("2. Read at 405 nm every 5 min for 30 min.")
                if s["op"] == "read"]) == 6
