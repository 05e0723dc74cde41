"""A step table written on its side: the header names the steps ("Step 1 | Step 2 | ..."), each
row is one field of every step ("What", "Volume", "Time", "Where"), a wrapped cell goes on in a
line with an empty label (plateflow/parse/transposed_tables.py).  Our own texts in several
wordings: the steps are read column by column, as one step a column."""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.bench import step_to_bench
from plateflow.parse.transposed_tables import transposed_tables_as_rows

MARKDOWN = """Alkaline phosphatase activity, 96-well clear plate

| | Step 1 | Step 2 | Step 3 | Step 4 |
|---|---|---|---|---|
| Action | lysate | pNPP substrate | incubate | read |
| Volume | 20 µL | 80 µL | - | - |
| Duration | - | - | 30 min | - |
| Temperature | - | - | 37 °C | - |
| Wells | columns 1-6 | all wells | - | - |
| Notes | | | | 405 nm |
"""

ALIGNED = """Luciferase run card (white 384-well plate). Steps run left to right.

Field      | Stage 1           | Stage 2            | Stage 3
-----------+-------------------+--------------------+------------------
Action     | cell lysate       | detection reagent  | read luminescence
Vol        | 10 uL             | 10 uL              | -
Time       | -                 | 10 min             | -
Temp       | -                 | room temp,         | -
           |                   | protected from     |
           |                   | light              |
Target     | rows A-D          | all wells          | all wells
"""

WRAPPED = """Protease screen card

            | Phase 1        | Phase 2          | Phase 3         | Phase 4
What        | wash buffer,   | inhibitor or     | casein          | read
            | 3 washes       | vehicle          | substrate       | absorbance
Amount      | 300 uL         | 25 uL            | 75 uL           | -
Time        | -              | 20 min           | 1 h             | -
Other       | -              | -                | -               | 450 nm
"""


def test_markdown_table_on_its_side_reads_one_step_a_column() -> None:
    steps = parse_protocol(MARKDOWN).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, ReadStep]
    lysate, substrate, wait, read = steps
    assert "lysate" in lysate.reagent and lysate.volume_ul == 20
    assert len((step_to_bench(lysate) or {}).get("wells", [])) == 48
    assert "pNPP" in substrate.reagent and substrate.volume_ul == 80
    assert wait.duration_s == 1800 and wait.temperature_c == 37
    assert read.wavelength_nm == 405


def test_aligned_columns_with_a_wrapped_cell() -> None:
    steps = parse_protocol(ALIGNED).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, ReadStep]
    assert steps[0].volume_ul == 10 and "lysate" in steps[0].reagent
    assert len((step_to_bench(steps[0]) or {}).get("wells", [])) == 96  # rows A-D, 384 wells
    assert steps[1].volume_ul == 10 and "detection" in steps[1].reagent
    assert steps[2].duration_s == 600
    assert 18 <= (step_to_bench(steps[2]) or {})["temperature_c"] <= 25
    assert steps[3].mode == "luminescence"


def test_label_cell_left_empty_and_a_wash_column() -> None:
    steps = parse_protocol(WRAPPED).instrument
    kinds = [type(s) for s in steps]
    assert kinds == [WashStep, DispenseStep, IncubateStep, DispenseStep, IncubateStep, ReadStep]
    assert steps[0].repeats == 3 and steps[0].volume_ul == 300
    assert "inhibitor" in steps[1].reagent and steps[1].volume_ul == 25
    assert steps[2].duration_s == 1200
    assert "casein" in steps[3].reagent and steps[3].volume_ul == 75
    assert steps[4].duration_s == 3600
    assert steps[5].wavelength_nm == 450


def test_rewrite_keeps_the_text_lines() -> None:
    out = transposed_tables_as_rows(ALIGNED)
    assert out.count("\n") == ALIGNED.count("\n")
    lines = out.split("\n")
    assert lines[2].startswith("| Step | Action | Vol | Time | Temp | Target |")
    assert lines[4].startswith("| 2 | detection reagent | 10 uL | 10 min | room temp, "
                               "protected from light | all wells |")


def test_tables_not_on_their_side_are_unchanged() -> None:
    plate_map = """Layout
   | 1 | 2 | 3 | 4
A  | S1 | S1 | U1 | U1
B  | S2 | S2 | U2 | U2
"""
    step_table = """| Step | Action | Volume |
|---|---|---|
| 1 | Add sample | 50 µL |
| 2 | Add conjugate | 50 µL |
"""
    no_fields = """| | Step 1 | Step 2 |
| Operator | Anna | Ben |
| Date | 3 May | 4 May |
"""
    for text in (plate_map, step_table, no_fields):
        assert transposed_tables_as_rows(text) == text
