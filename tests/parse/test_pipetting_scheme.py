"""A kit's pipetting scheme (well types down, liquids across) is one addition per liquid and
volume, column after column, to the rows' wells; a kit's "the plate is coated with X" is how
the plate comes, no step.  Tables and sentences written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

SCHEME = """Cortisol EIA, instructions for use

Assay procedure
1. Bring all reagents to room temperature.
2. Pipette the reagents as in the scheme below, column by column.

{table}

3. Incubate for 1 hour at room temperature on a shaker at 600 rpm.
4. Wash 3 times with 300 uL of wash buffer.
5. Add 100 uL of TMB to all wells. Incubate 20 minutes in the dark.
6. Add 100 uL of stop solution and read at 450 nm.
"""

MARKDOWN = """| Well type | Wells | Diluent | Calibrator / Sample | Tracer | Antiserum |
|---|---|---|---|---|---|
| NSB | A1, A2 | 100 µL | - | 50 µL | - |
| B0 | B1, B2 | 50 µL | - | 50 µL | 50 µL |
| Calibrators | C1-H2 | - | 50 µL | 50 µL | 50 µL |
| Samples | A3-H12 | - | 50 µL | 50 µL | 50 µL |"""

NO_DASHES = """| Wells | Positions | Diluent | Calibrator / Sample | Tracer | Antiserum |
| NSB | A1-A2 | 100 uL | | 50 uL | |
| B0 | B1-B2 | 50 uL | | 50 uL | 50 uL |
| Calibrators | C1-H2 | | 50 uL | 50 uL | 50 uL |
| Samples | A3-H12 | | 50 uL | 50 uL | 50 uL |"""

THREE_LIQUIDS = """| Type | Wells | Buffer | Sample | Conjugate |
| Blank | A1-B1 | - | - | - |
| NSB | C1-D1 | 150 µL | - | 50 µL |
| Calibrators | E1-H2 | - | 100 µL | 50 µL |
| Samples | A3-H12 | - | 100 µL | 50 µL |"""


def _additions(table: str) -> list[tuple[str, float, int]]:
    steps = parse_protocol(SCHEME.format(table=table)).instrument
    return [(s.reagent, s.volume_ul, len(s.target)) for s in steps
            if isinstance(s, DispenseStep) and isinstance(s.target, list)]


@pytest.mark.parametrize("table", [MARKDOWN, NO_DASHES])
def test_each_liquid_column_is_an_addition_per_volume(table: str) -> None:
    assert _additions(table) == [
        ("Diluent", 100.0, 2), ("Diluent", 50.0, 2), ("Calibrator / Sample", 50.0, 92),
        ("Tracer", 50.0, 96), ("Antiserum", 50.0, 94)]


def test_a_blank_row_gets_nothing_and_the_steps_after_the_table_follow() -> None:
    steps = parse_protocol(SCHEME.format(table=THREE_LIQUIDS)).instrument
    ops = [s.op for s in steps]
    assert ops[:3] == ["dispense", "dispense", "dispense"]
    assert ops[3:] == ["incubate", "wash", "dispense", "incubate", "dispense", "read"]
    assert [len(s.target) for s in steps[:3]] == [2, 88, 90]
    # the sentence that only points at the table adds nothing of its own
    assert not [s for s in steps if isinstance(s, DispenseStep) and s.volume_ul is None]


def test_a_table_of_other_columns_is_no_scheme() -> None:
    table = ("| Columns | Contents | Volume |\n| 1-2 | Standards | 100 µL |\n"
             "| 3-12 | Samples | 100 µL |")
    steps = parse_protocol(SCHEME.format(table=table)).instrument
    assert not [s for s in steps if isinstance(s, DispenseStep) and s.reagent == "Volume"]


@pytest.mark.parametrize("sentence", [
    "The plate is coated with goat anti-mouse IgG.",
    "The wells are coated with a capture antibody specific for IL-6.",
    "Strips are coated with antigen.",
])
def test_a_kits_coated_plate_is_its_start_not_a_step(sentence: str) -> None:
    text = ("Kit\n\n9.1 General\nAll reagents must be at room temperature before use.\n"
            f"{sentence}\n\n9.2 Add 100 uL of sample to each well.\n9.3 Read at 450 nm.\n")
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["dispense", "read"]
    assert [p.how for p in protocol.plate_start] == ["coated"]


def test_a_coating_told_with_its_volume_and_time_is_a_step() -> None:
    text = ("Kit\n\nProcedure\n1. The plate is coated with 100 uL of capture antibody "
            "overnight at 4 C.\n2. Add 100 uL of sample to each well.\n3. Read at 450 nm.\n")
    ops = [s.op for s in parse_protocol(text).instrument]
    assert ops[:2] == ["dispense", "incubate"]
