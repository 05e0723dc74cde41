"""A titration that sends each liquid to its own rows or columns (parse/clauses.py): "100 µL
of X into rows A to G; 100 µL PBS into row H" is two dispenses with their own wells, the
second one's verb left out after the semicolon."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.clauses import split_clauses


def dispenses(line: str) -> list[dict]:
    text = f"Titration\n\n1. {line}\n2. Incubate overnight at 4 °C.\n"
    return [s for s in to_bench(parse_protocol(text))["instrument"] if s["op"] == "dispense"]


@pytest.mark.parametrize(("line", "first", "second"), [
    ("Add 100 µL of capture antibody to rows A to G; 100 µL PBS to row H.", 84, 12),
    ("Coating: 100 µL of the row's antibody dilution into every well of rows A-F; "
     "100 µL of coating buffer into rows G and H.", 72, 24),
    ("Pipette 50 µL antigen into columns 1, 3, 5, 7, 9 and 11; 50 µL of diluent into "
     "columns 2, 4, 6, 8, 10 and 12.", 48, 48),
    ("Dispense 100 µL capture antibody into wells A1-D12; 100 µL of blocking buffer into the "
     "wells of rows E-H.", 48, 48),
])
def test_a_second_liquid_after_a_semicolon_is_a_dispense_of_its_own(line, first, second):
    steps = dispenses(line)
    assert [len(s["wells"]) for s in steps] == [first, second]
    assert not set(steps[0]["wells"]) & set(steps[1]["wells"])


@pytest.mark.parametrize("line", [
    "Pipette 100 µL substrate into each well; 50 µL for half-area plates.",
    "Add 100 µL of conjugate to each well; 100 µL is enough for one strip.",
    "Add 50 µL of sample to the wells; use 25 µL when the sample is scarce.",
])
def test_a_semicolon_without_a_new_destination_does_not_cut(line):
    pieces = split_clauses(line)
    assert not any(p.lstrip().startswith(("50 µL for", "100 µL is")) for p in pieces)
    assert len(dispenses(line)) == 1


@pytest.mark.parametrize(("line", "first", "second"), [
    ("Add 50 µL of sample to columns 1-6, 50 µL of diluent to columns 7-12.",
     ["A1", "H6"], ["A7", "H12"]),
    ("Pipette 100 µL of antigen into the odd columns and 100 µL of diluent into the even "
     "columns.", ["A1", "H11"], ["A2", "H12"]),
    ("Rows A-D receive 100 µL of capture antibody; rows E-H receive 100 µL of PBS.",
     ["A1", "D12"], ["E1", "H12"]),
    ("The odd columns get 50 µL of antigen; the even columns get 50 µL of diluent.",
     ["A1", "H11"], ["A2", "H12"]),
    ("Coat rows A-G with 100 µL of the capture dilutions and row H with 100 µL PBS.",
     ["A1", "G12"], ["H1", "H12"]),
    ("Block rows A-D with 200 µL of 1 % BSA and rows E-H with 200 µL of casein.",
     ["A1", "D12"], ["E1", "H12"]),
    ("Fill column 1 with 50 µL buffer, column 2 with 50 µL water.", ["A1", "H1"], ["A2", "H2"]),
])
def test_each_liquid_of_a_titration_goes_to_its_own_lines(line, first, second):
    steps = dispenses(line)
    assert len(steps) == 2
    assert [steps[0]["wells"][0], steps[0]["wells"][-1]] == first
    assert [steps[1]["wells"][0], steps[1]["wells"][-1]] == second
    assert not set(steps[0]["wells"]) & set(steps[1]["wells"])


@pytest.mark.parametrize(("where", "count", "first"), [
    ("into the odd columns", 48, "A1"),
    ("to the even-numbered rows", 48, "B1"),
    ("rows A-D of the odd columns", 24, "A1"),
])
def test_odd_and_even_lines_are_every_other_line(where, count, first):
    from plateflow.parse.wells import GRIDS, line_wells
    wells = line_wells(where, GRIDS[96])
    assert len(wells) == count and wells[0] == first


@pytest.mark.parametrize("line", [
    "Each well receives 50 µL of substrate.",
    "Every well gets 100 µL of stop solution.",
    "All wells of row A receive 50 µL of blank.",
])
def test_wells_that_receive_a_liquid_are_its_destination(line):
    steps = dispenses(line)
    assert len(steps) == 1
    assert steps[0]["reagent"] in ("substrate", "stop solution", "blank")


@pytest.mark.parametrize(("line", "counts"), [
    ("Columns 1-10: 100 µL detection antibody; columns 11-12: 100 µL diluent.", [80, 16]),
    ("Rows A-D: 50 µL standard; rows E-H: 50 µL sample.", [48, 48]),
    ("Wells A1-A3: 20 µL blank; wells B1-B3: 20 µL control; wells C1-H12: 20 µL sample.",
     [3, 3, 72]),
])
def test_labelled_lines_after_semicolons_are_dispenses_of_their_own(line, counts):
    assert [len(s["wells"]) for s in dispenses(line)] == counts


@pytest.mark.parametrize(("line", "count"), [
    ("Add 100 µL of detection antibody to columns 1-2 (400 ng/mL), 3-4 (200 ng/mL) and 5-6 "
     "(100 ng/mL).", 48),
    ("Add 50 µL of capture to rows A-B (2 µg/mL), C-D (1 µg/mL).", 48),
    ("Add 50 µL of diluent to columns 1-2 (blank) and 11-12 (background).", 32),
])
def test_a_note_in_brackets_between_ranges_keeps_the_ranges_together(line, count):
    assert [len(s["wells"]) for s in dispenses(line)] == [count]


@pytest.mark.parametrize("line", [
    "Add 100 µL of substrate to columns 1-6, 50 µL to columns 7-12.",
    "Add 100 µL of substrate to rows A-D; 50 µL to rows E-H.",
    "Pipette 100 µL substrate into wells A1-D12 and 50 µL into wells E1-H12.",
])
def test_a_second_volume_with_no_liquid_is_more_of_the_same_liquid(line):
    steps = dispenses(line)
    assert [(s["reagent"], s["volume_ul"], len(s["wells"])) for s in steps] == [
        ("substrate", 100.0, 48), ("substrate", 50.0, 48)]


@pytest.mark.parametrize(("where", "first", "last", "count"), [
    ("to the first 3 columns", "A1", "H3", 24),
    ("to the last 2 columns", "A11", "H12", 16),
    ("into the last two rows", "G1", "H12", 24),
    ("the first 3 columns of rows A-D", "A1", "D3", 12),
])
def test_the_lines_at_one_end_of_the_plate(where, first, last, count):
    from plateflow.parse.wells import GRIDS, line_wells
    wells = line_wells(where, GRIDS[96])
    assert (wells[0], wells[-1], len(wells)) == (first, last, count)


@pytest.mark.parametrize(("line", "ops"), [
    ("The wells are given 2 min to drain.", []),
    ("Rows A-H get 3 washes with PBS.", ["wash"]),
    ("Each well gets 2 h at room temperature.", ["incubate"]),
])
def test_wells_that_get_a_time_or_a_wash_get_no_addition(line, ops):
    text = f"Assay\n\n1. Add 100 µL of sample to each well.\n2. {line}\n3. Read at 450 nm.\n"
    steps = to_bench(parse_protocol(text))["instrument"]
    assert [s["op"] for s in steps] == ["dispense", *ops, "read"]
