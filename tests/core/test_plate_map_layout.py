"""A plate map drawn as a grid (",1,2,...,12" then a row per plate row) is a layout as the
lab keeps it: read as the list format would be, each refusal naming its line."""

from __future__ import annotations

import pytest

from plateflow.errors import LayoutError
from plateflow.model.layout import WellRole
from plateflow.model.layout_io import parse_layout_csv
from plateflow.model.plate_map import is_plate_map


def _grid(rows: list[str], columns: int = 4) -> str:
    return ",".join(["", *map(str, range(1, columns + 1))]) + "\n" + "\n".join(rows) + "\n"


def _wells(text: str) -> dict[str, object]:
    return {w.well: w for w in parse_layout_csv(text).wells}


def test_a_grid_names_each_well_by_its_row_and_column():
    wells = _wells(_grid(["A,STD_1,STD_1,SAMPLE_01,SAMPLE_01", "B,STD_2,STD_2,Blank,",
                          "C,Ctrl_LOW,Ctrl_HIGH,,"]))
    assert sorted(wells) == ["A1", "A2", "A3", "A4", "B1", "B2", "B3", "C1", "C2"]
    assert wells["A1"].role is WellRole.CALIBRANT and wells["B2"].level == 2
    assert wells["A4"].role is WellRole.SAMPLE and wells["A4"].sample == "SAMPLE_01"
    assert wells["A4"].replicate == 2
    assert wells["B3"].role is WellRole.BLANK
    control = wells["C1"]
    assert control.role is WellRole.CONTROL and "LOW" in (control.label or control.sample or "")


@pytest.mark.parametrize("cells", [
    ["STD 300 pg/mL", "STD 150 pg/mL", "STD 75 pg/mL", "STD 0 pg/mL"],
    ["Std_300", "Std_150", "Std_75", "Std_0"],
    ["standard 300", "standard 150", "standard 75", "standard 0"],
])
def test_a_standard_s_number_is_its_concentration_and_level_1_the_highest(cells):
    wells = _wells(_grid(["A," + ",".join(cells)]))
    assert [wells[f"A{n}"].concentration for n in range(1, 5)] == [300, 150, 75, 0]
    assert [wells[f"A{n}"].level for n in range(1, 5)] == [1, 2, 3, 4]


def test_bare_s_numbers_are_standards_unless_the_map_names_its_standards():
    kit = _wells(_grid(["A,S1,S2,S3,S4", "B,U1,U2,U3,U4"]))
    assert all(kit[f"A{n}"].role is WellRole.CALIBRANT for n in range(1, 5))
    assert all(kit[f"B{n}"].role is WellRole.SAMPLE for n in range(1, 5))
    lab = _wells(_grid(["A,STD 10,STD 5,STD 0,", "B,S01,S02,S03,S04"]))
    assert all(lab[f"B{n}"].role is WellRole.SAMPLE for n in range(1, 5))


@pytest.mark.parametrize(("cell", "role"), [
    ("no enzyme blank", WellRole.BLANK), ("vehicle control", WellRole.CONTROL),
    ("NSB", WellRole.BLANK), ("B0", WellRole.CONTROL), ("Serum 7", WellRole.SAMPLE),
])
def test_a_cell_s_role_word_says_its_role(cell, role):
    assert _wells(_grid([f"A,{cell},,,"]))["A1"].role is role


def test_a_384_well_grid_needs_its_size_declared():
    header = ",".join(["", *map(str, range(1, 25))])
    text = "# plate: 384\n" + header + "\nP," + ",".join(["sample"] * 24) + "\n"
    layout = parse_layout_csv(text)
    assert layout.plate.size == 384 and len(layout.wells) == 24


def test_a_cell_beyond_the_numbered_columns_is_refused_with_its_line():
    with pytest.raises(LayoutError, match="line 3: a cell beyond column 4"):
        parse_layout_csv(_grid(["A,S1,S2,S3,S4", "B,U1,U2,U3,U4,U5"]))


def test_a_list_layout_is_no_grid():
    assert not is_plate_map(["well", "role", "level"])
    assert not is_plate_map(["", "1", "3", "4"])
    assert is_plate_map(["", "1", "2", "3", ""])


@pytest.mark.parametrize(("first", "second"), [("PC", "NC"), ("POS", "NEG"),
                                                ("Positive", "Negative")])
def test_controls_named_by_their_role_word_alone_are_two_liquids(first: str, second: str):
    """A positive and a negative control are two tubes: were both read as a bare
    "control", one tube filled both and the kit's validity check could not be made."""
    wells = _wells(_grid([f"A,{first},{first},S01,S01", f"B,{second},{second},S02,S02"]))
    assert wells["A1"].role is WellRole.CONTROL and wells["B1"].role is WellRole.CONTROL
    assert wells["A1"].liquid() != wells["B1"].liquid()
    assert wells["A1"].liquid() == wells["A2"].liquid()
