"""A step table pasted from a spreadsheet: merged header cells over a units row, a sum row,
a correction row below the plan (issue 13, tables of per-well volumes)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, ShakeStep
from plateflow.parse import parse_protocol

T = "\t"


def _sheet(header: list[str], units: list[str], rows: list[list[str]]) -> str:
    width = max(len(header), len(units), *map(len, rows))
    pad = lambda cells: T.join(cells + [""] * (width - len(cells)))  # noqa: E731
    return "\n".join([pad(header), pad(units), *map(pad, rows)]) + "\n"


_SHEETS = [
    _sheet(["Step", "Action", "", "Volume", "", "Conditions", "", "", "Check"],
           ["", "", "", "uL/well", "", "time", "temp", "shaking", ""],
           [["1", "Sample or standard", "", "10", "", "", "", "", "duplicates; see map"],
            ["2", "Working reagent (warm)", "", "200", "", "", "", "", "multichannel; fresh"],
            ["3", "Mix", "", "", "", "10 s", "", "plate shaker", ""],
            ["4", "Incubate", "", "", "", "30 min", "37C", "", "lid on"],
            ["5", "Read", "", "", "", "", "", "", "A593"]]),
    _sheet(["#", "What", "Amount", "", "Timing", ""],
           ["", "", "(uL)", "", "min", "°C"],
           [["1", "Sample or standard", "10", "", "", ""],
            ["2", "Working reagent", "200", "", "", ""],
            ["3", "Shake", "", "", "0.5", ""],
            ["4", "Incubate", "", "", "30", "37"],
            ["5", "Read at 593 nm", "", "", "", ""]]),
]


@pytest.mark.parametrize("sheet", _SHEETS)
def test_a_merged_header_over_a_units_row_heads_the_table(sheet):
    steps = parse_protocol("FRAP plate\n\n" + sheet).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, ShakeStep, IncubateStep,
                                        ReadStep]
    assert [steps[0].volume_ul, steps[1].volume_ul, steps[3].duration_s] == [10, 200, 1800]


@pytest.mark.parametrize("note", [
    "CORRECTION (EK 12/11): use 20 uL sample/standard + 180 uL working reagent; all else same",
    "Erratum: use 20 ul of sample or standard and 180 ul of working reagent instead",
    "Update 3/2: now 20 uL sample, 180 uL working reagent (all else as above)",
])
def test_a_correction_below_the_plan_gives_the_additions_their_new_volumes(note):
    text = ("FRAP plate\n\n1. Add 10 uL sample or standard to each well.\n"
            "2. Add 300 uL working reagent to each well.\n3. Incubate 30 min at 37 C.\n"
            "4. Read at 593 nm.\n\nTotal vol 310 uL - too much for our plates.\n" + note + "\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, ReadStep]
    assert [steps[0].volume_ul, steps[1].volume_ul] == [20, 180]
