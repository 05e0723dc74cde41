"""A two-column SOP (instruction | remark) flattened into text: the header line names the two
columns ("Step | Note", "Action | Comment"), each row is "instruction | remark", and a wrapped
instruction or remark goes on in the next row (plateflow/parse/note_columns.py).  The
instructions are the steps; the remarks add none.  Our own texts in several wordings."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.note_columns import note_columns_as_text

STEP_NOTE = """LDH release assay (96-well)
Step | Note
1. Add 20 µL lysis solution to | max-release control;
wells A12, B12 and C12 | the other wells get none
2. Incubate 45 min at 37 °C | do not exceed 60 min
3. Transfer plate to the bench | let it cool
 | for about 5 min
4. Add 50 µL reaction mix per well | add 50 µL more if the
 | signal is weak
5. Read absorbance at 490 nm | subtract 680 nm
"""

ACTION_COMMENT = """Action | Comment
- Wash the wells 3x with 200 µL PBS | keeps serum away
- Add 100 µL substrate per well | warm it to RT first,
 | 30 min on the bench
- Incubate 20 min at room temperature | in the dark
- Read absorbance at 405 nm | within 10 min
"""

PROCEDURE_WHY = """Reagents
Substrate: 1 tablet in 10 mL buffer | fresh each day

Procedure | Why
1) Dispense 75 µL buffer to | the blank
columns 11 and 12
2) Incubate 1 h at 37 °C | enzyme works best at 37 °C
3) Read fluorescence, ex 340 / em 450 | gain 80
"""


def test_a_step_note_sop_is_read_as_its_steps() -> None:
    steps = parse_protocol(STEP_NOTE).instrument
    assert [s.op for s in steps] == ["dispense", "incubate", "dispense", "read"]
    first = steps[0]
    assert isinstance(first, DispenseStep) and first.volume_ul == 20
    assert first.target == ["A12", "B12", "C12"]  # the wrapped instruction, joined
    assert isinstance(steps[1], IncubateStep) and steps[1].duration_s == 2700
    # the remark's "add 50 µL more" is no second addition
    assert isinstance(steps[2], DispenseStep) and steps[2].volume_ul == 50
    assert isinstance(steps[3], ReadStep) and steps[3].wavelength_nm == 490


def test_an_action_comment_sop() -> None:
    steps = parse_protocol(ACTION_COMMENT).instrument
    assert [s.op for s in steps] == ["wash", "dispense", "incubate", "read"]
    assert isinstance(steps[0], WashStep) and steps[0].repeats == 3
    assert isinstance(steps[2], IncubateStep) and steps[2].duration_s == 1200  # not 30 min


def test_a_procedure_why_sop_after_a_reagent_list() -> None:
    steps = parse_protocol(PROCEDURE_WHY).instrument
    assert [s.op for s in steps] == ["dispense", "incubate", "read"]
    assert steps[0].target == [f"{r}{c}" for c in (11, 12) for r in "ABCDEFGH"]


def test_the_text_keeps_its_lines() -> None:
    for text in (STEP_NOTE, ACTION_COMMENT, PROCEDURE_WHY):
        assert note_columns_as_text(text).count("\n") == text.count("\n")


@pytest.mark.parametrize("text", [
    # a table of other columns, a Markdown table and a text with no header are left alone
    "Reagent | Volume\nPBS | 100 µL\nTMB | 50 µL\n",
    "| Step | Note |\n|---|---|\n| Add 50 µL X | fresh |\n",
    "1. Add 50 µL X | fresh\n2. Read at 450 nm | blank first\n",
])
def test_other_bars_are_left_alone(text: str) -> None:
    assert note_columns_as_text(text) == text
