"""Explicit well targets (issue 13, FORMAT.md v1.1 ``wells``): names, ranges, rows, columns,
"the same wells", "the remaining wells", and the plate size the text names."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.wells import explicit_wells, line_wells, plate_grid, well_reference


def _rect(rows: str, first: int, last: int) -> set[str]:
    return {f"{r}{c}" for r in rows for c in range(first, last + 1)}


def _targets(text: str) -> list:
    return [s.target for s in parse_protocol(text).instrument
            if isinstance(s, DispenseStep | WashStep)]


@pytest.mark.parametrize("text, wells", [
    ("Add 25 µL of assay diluent to wells B2-G11.", _rect("BCDEFG", 2, 11)),
    ("Pipette 50 µl blocking buffer into wells A1 to D6.", _rect("ABCD", 1, 6)),
    ("Dispense 10 µL of substrate into wells C3–F8 only.", _rect("CDEF", 3, 8)),
    ("Add 40 µL of calibrator to wells C1-C6.", _rect("C", 1, 6)),
    ("Add 15 µl diluent to wells A1, A2 and B7.", {"A1", "A2", "B7"}),
])
def test_a_written_range_is_the_rectangle_of_its_corners(text, wells):
    (target,) = _targets(text)
    assert set(target) == wells


@pytest.mark.parametrize("text, wells", [
    ("Add 100 µL of PBS to row B.", _rect("B", 1, 12)),
    ("Add 30 µL of buffer to columns 1-2.", _rect("ABCDEFGH", 1, 2)),
    ("Dispense 40 µl conjugate into all wells of column 5.", _rect("ABCDEFGH", 5, 5)),
    ("Fill rows A and B with 200 µL of blocking buffer.", _rect("AB", 1, 12)),
])
def test_rows_and_columns_name_their_wells(text, wells):
    (target,) = _targets(text)
    assert set(target) == wells


@pytest.mark.parametrize("second", [
    "Add 50 µL of detection antibody to the same wells.",
    "Then pipette 50 µl of detection antibody into these wells.",
    "Dispense 50 µL detection antibody into those wells as well.",
])
def test_the_same_wells_are_the_wells_of_the_step_before(second):
    targets = _targets(f"Add 50 µL of standard to wells A1-A8. {second}")
    assert targets[1] == targets[0] == [f"A{c}" for c in range(1, 9)]


@pytest.mark.parametrize("second", [
    "Add 100 µL of sample to the remaining wells.",
    "Pipette 100 µl of sample into all other wells.",
    "Fill the rest of the wells with 100 µL of sample.",
])
def test_the_remaining_wells_are_the_plate_wells_no_step_named(second):
    targets = _targets(f"Add 100 µL of sample diluent to wells A1-H2. {second}")
    assert len(targets[1]) == 80 and not set(targets[1]) & set(targets[0])


@pytest.mark.parametrize("first", [
    "Use a 384-well plate.", "All steps run in a black 384 well plate.",
    "This assay uses 384-well microplates.",
])
def test_rows_span_the_plate_the_text_names(first):
    (target,) = _targets(f"{first}\nAdd 10 µL of buffer to row P.")
    assert target == [f"P{c}" for c in range(1, 25)]


def test_wells_outside_the_plate_are_not_targets():
    assert plate_grid("no size").holds("H12") and not plate_grid("no size").holds("P1")
    (target,) = _targets("Add 10 µL of buffer to each well.")
    assert target == "all"


def test_a_lone_well_like_token_is_no_target():
    """"H2O" or "A450" are no wells; a well name counts after "well(s)" or in a range/list."""
    assert explicit_wells("add 50 µL H2O") == []
    assert explicit_wells("read the A450") == []
    assert line_wells("columns 13-14") == []


def test_bench_output_lists_explicit_wells_and_only_those():
    text = ("Add 25 µL of assay diluent to wells B2-G11.\nAdd 50 µL of substrate to each well.\n"
            "Wash wells B2-G11 three times with 200 µL PBS.\n"
            "Transfer 50 µL from column 1 to column 2.")
    steps = to_bench(parse_protocol(text))["instrument"]
    assert set(steps[0]["wells"]) == _rect("BCDEFG", 2, 11)
    assert "wells" not in steps[1]
    wash = next(s for s in steps if s["op"] == "wash")
    assert len(wash["wells"]) == 60
    transfer = next(s for s in steps if s["op"] == "transfer")
    assert set(transfer["wells"]) == _rect("ABCDEFGH", 2, 2)  # the destination wells


@pytest.mark.parametrize("text, kind", [
    ("to the same wells", "same"), ("into these wells", "same"),
    ("in dieselben Vertiefungen", "same"), ("dans les mêmes puits", "same"),
    ("a los mismos pocillos", "same"),
    ("to the remaining wells", "remaining"), ("in die restlichen Vertiefungen", "remaining"),
    ("dans les puits restants", "remaining"), ("en los pocillos restantes", "remaining"),
    ("to each well", None), ("to the wells", None),
])
def test_well_references_come_from_the_word_table(text, kind):
    assert well_reference(text) == kind


@pytest.mark.parametrize("text, lines", [
    ("to all wells in columns 3, 5, 7, 9, and 11 of the plate", ("col", [3, 5, 7, 9, 11])),
    ("into columns 2, 4 and 6", ("col", [2, 4, 6])),
    ("pipette into rows A, C & E", ("row", "ACE")),
])
def test_three_or_more_listed_lines_are_all_those_lines(text, lines):
    kind, which = lines
    if kind == "col":
        expected = {f"{r}{c}" for r in "ABCDEFGH" for c in which}
    else:
        expected = {f"{r}{c}" for r in which for c in range(1, 13)}
    assert set(line_wells(text)) == expected


@pytest.mark.parametrize("sentence", [
    "Add 100 µL of TMB to all wells column by column (start with column 1, then column 2).",
    "Add 100 µL of TMB to every well, row by row, beginning with row A and then row B.",
    "Add 100 µL of TMB to each well one column at a time (column 1 first, then column 2).",
])
def test_an_order_of_going_through_all_wells_is_no_target(sentence):
    step = parse_protocol(f"1. {sentence}\n2. Read at 450 nm.\n").instrument[0]
    assert step.target == "all"
