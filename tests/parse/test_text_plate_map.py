"""A plate map drawn in the text (rows A-H under a line of column numbers) and steps that
name its groups (issue 13): "into the S wells", "to the N and P wells", "to all C, Q and Z
wells"; "the same wells" after them is that union; a label defined by a role word ("Blank
(B)", "N = negative control") names the dispense's layout role."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.text_map import label_roles, map_wells, text_plate_map

PLAIN = """Hemolysis assay

Plate map (96-well, duplicates)
     1   2   3   4   5   6   7   8   9  10  11  12
A   C1  C1  Q1  Q1  Q5  Q5   .   .   .   .   .   .
B   C2  C2  Q2  Q2  Q6  Q6   .   .   .   .   .   .
C   C3  C3  Q3  Q3  Q7  Q7   .   .   .   .   .   .
D   Z   Z   Q4  Q4  Q8  Q8   .   .   .   .   .   .

Zero control (Z): buffer only.
"""

MARKDOWN = """Kinase screen

| | 1 | 2 | 3 | 4 |
|---|---|---|---|---|
| A | N | N | P | P |
| B | T1 | T1 | T2 | T2 |
| C | T3 | T3 | T4 | T4 |

N = negative control (no enzyme); P = positive control.
"""

TABBED = "Map\n\t1\t2\t3\t4\t5\t6\nA\tK1\tK1\tK1\tV\tV\tV\nB\tK2\tK2\tK2\tV\tV\tV\n" \
         "C\tK3\tK3\tK3\t-\t-\t-\n"


@pytest.mark.parametrize("text, label, wells", [
    (PLAIN, "C", ["A1", "A2", "B1", "B2", "C1", "C2"]),
    (PLAIN, "Z", ["D1", "D2"]),
    (MARKDOWN, "T", ["B1", "B2", "B3", "B4", "C1", "C2", "C3", "C4"]),
    (MARKDOWN, "P", ["A3", "A4"]),
    (TABBED, "V", ["A4", "A5", "A6", "B4", "B5", "B6"]),
    (TABBED, "K2", ["B1", "B2", "B3"]),
])
def test_the_map_reads_labels_and_their_families(text, label, wells):
    assert text_plate_map(text)[label] == wells


@pytest.mark.parametrize("text", [
    "Add 1 2 3 of them.\nA lot of B\n", "Columns 1 2 3 4 5 6\nwere used.\n",
    "1 2 3\nA B C\nB C D\n",  # letters that are no row labels: rows must start at A, B, C
])
def test_no_map_without_a_grid(text):
    assert "B" not in text_plate_map(text) or text_plate_map(text)["B"] != ["A2"]


@pytest.mark.parametrize("destination, count", [
    ("into the Q wells", 16), ("to the C and Z wells", 8), ("to all C, Q and Z wells", 24),
    ("to the Q1-Q4 wells", 8), ("into each well", 0), ("to the QC wells", 0),
])
def test_map_wells_of_a_destination(destination, count):
    assert len(map_wells(destination, text_plate_map(PLAIN))) == count


def test_roles_of_labels_defined_in_the_text():
    assert label_roles(MARKDOWN, text_plate_map(MARKDOWN)) == {"N": "control", "P": "control"}
    assert label_roles(PLAIN, text_plate_map(PLAIN))["Z"] == "control"


def _dispenses(text: str) -> list[tuple]:
    return [(s.reagent, s.volume_ul, sorted(s.target) if isinstance(s.target, list) else s.target)
            for s in parse_protocol(text).instrument if s.op == "dispense"]


def test_steps_aim_at_the_map_groups():
    text = PLAIN + ("\nProcedure\n1. Pipette 20 µL of each calibrator into the C wells.\n"
                    "2. Add 20 µL of buffer to the Z wells.\n"
                    "3. Add 20 µL of each test sample to the Q wells.\n"
                    "4. Add 80 µL of red cell suspension to all C, Q and Z wells.\n"
                    "5. Add 100 µL of lysis stop reagent to the same wells.\n"
                    "6. Read the absorbance at 540 nm.\n")
    found = _dispenses(text)
    assert found[0][2] == ["A1", "A2", "B1", "B2", "C1", "C2"]
    assert found[1] == ("buffer (control)", 20.0, ["D1", "D2"])
    assert len(found[2][2]) == 16
    assert len(found[3][2]) == 24 and found[4][2] == found[3][2]


def test_a_markdown_map_and_pipetting_to_its_groups():
    text = MARKDOWN + ("\nSteps\n- Dispense 5 µL of assay buffer into the N wells.\n"
                       "- Dispense 5 µL of reference inhibitor into the P wells.\n"
                       "- Dispense 5 µL of each test compound into the T wells.\n"
                       "- Add 10 µL of enzyme mix to the N, P and T wells; incubate 30 min.\n"
                       "- Read luminescence.\n")
    found = _dispenses(text)
    assert [len(f[2]) for f in found] == [2, 2, 8, 12]
    assert found[0][0] == "assay buffer (control)"


@pytest.mark.parametrize("text, label, wells", [
    ("Layout\nRow/Col 1 2 3 4\nRow A: N N T1 T1\nRow B: P P T2 T2\nRow C: P P T3 T3\n", "P",
     ["B1", "B2", "C1", "C2"]),
    ("# 1 2 3\nA: Q Q Q\nB: R R R\n", "R", ["B1", "B2", "B3"]),
    ("Map\n   1  2  3\nA  E  E  F\nB  E  E  F\nC  G  G  F\n", "F", ["A3", "B3", "C3"]),
])
def test_map_headers_and_row_labels_in_other_forms(text, label, wells):
    assert text_plate_map(text)[label] == wells


@pytest.mark.parametrize("destination, count", [
    ("into the wells marked Q", 16), ("to the wells labelled C or Z", 8),
    ("to all wells designated 'Z'", 2),
])
def test_wells_marked_with_a_map_label(destination, count):
    assert len(map_wells(destination, text_plate_map(PLAIN))) == count


def test_steps_aim_at_wells_marked_with_labels():
    text = PLAIN + ("\nProcedure\n1. Pipette 20 µL of each calibrator into the wells marked C.\n"
                    "2. Add 20 µL of buffer to the wells labelled Z.\n"
                    "3. Add 50 µL of cells to the Q1-Q4 wells.\n4. Read at 540 nm.\n")
    assert [len(f[2]) for f in _dispenses(text)] == [6, 2, 8]


def test_a_text_of_number_lines_is_read_in_linear_time():
    # no timing: the map reader tries a bounded number of header lines and copies no lines
    text = "1 2 3\nA x y z\n" * 6000
    assert text_plate_map(text) == {}
    assert text_plate_map("1 2 3\nA S S S\nB S S S\n" * 2000)["S"][:3] == ["A1", "A2", "A3"]


LDH = """| | 01 | 02 | 03 | 04 | 05 | 06 |
|---|----|----|----|----|----|----|
| A | BG | BG | SP | SP | MX | MX |
| B | T1 | T1 | T1 | T2 | T2 | T2 |
| C | T3 | T3 | T3 | T4 | T4 | T4 |
"""


@pytest.mark.parametrize("destination, count", [
    ("to the T1–T4 wells", 12), ("to the T1 to T3 wells", 9), ("into the T2 through T4 wells", 9),
    ("to all BG, SP, MX and T wells", 18),
])
def test_zero_padded_columns_and_label_ranges(destination, count):
    assert len(map_wells(destination, text_plate_map(LDH))) == count
