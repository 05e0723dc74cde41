"""A quick-reference step table and the detailed procedure that tells it again are one run;
step-table rows that count wash cycles in the volume are washes, a limit in the time column
and a temperature alone are no wait; "pre-wash" is a wash."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol

TABLE = """\
| Step | Reagent            | Volume     | Time            | Temperature |
|------|--------------------|------------|-----------------|-------------|
| 1    | Standards/samples  | 100 µL     | 2 h             | RT          |
| 2    | Wash buffer        | 3 x 300 µL | -               | RT          |
| 3    | Detection antibody | 100 µL     | 1 h             | RT          |
| 4    | Wash buffer        | 3 x 300 µL | -               | RT          |
| 5    | TMB substrate      | 100 µL     | 15 min          | RT          |
| 6    | Stop solution      | 50 µL      | -               | -           |
| 7    | Read 450 nm        | -          | within 30 min   | -           |
"""
PROCEDURE = """\
1. Add 100 µL of standard or sample to each well and incubate for 2 h at room temperature.
2. Wash 3 times with 300 µL wash buffer.
3. Add 100 µL of detection antibody and incubate for 1 h at room temperature.
4. Wash 3 times with 300 µL wash buffer.
5. Add 100 µL TMB substrate and incubate 15 min at room temperature in the dark.
6. Add 50 µL stop solution.
7. Read the absorbance at 450 nm.
"""


def _ops(text: str) -> list[str]:
    return [s.op for s in parse_protocol(text).instrument]


RUN = ["dispense", "incubate", "wash", "dispense", "incubate", "wash", "dispense", "incubate",
       "dispense", "read"]


@pytest.mark.parametrize("text", [
    "ELISA - quick reference\n\n" + TABLE + "\nDetailed procedure\n" + PROCEDURE,
    "ELISA\n\nProcedure\n" + PROCEDURE + "\nAt the bench\n\n" + TABLE,
    "ELISA worksheet\n\n" + TABLE + "\nThe steps in full:\n" + PROCEDURE,
])
def test_a_table_and_the_procedure_that_tells_it_again_are_one_run(text: str) -> None:
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == RUN
    assert any("tells again" in w for w in protocol.warnings)
    # the procedure's steps are kept: its darkness is there
    assert any(isinstance(s, IncubateStep) and s.dark for s in protocol.instrument)


def test_a_table_alone_is_the_protocol() -> None:
    steps = parse_protocol("ELISA\n\n" + TABLE).instrument
    assert [s.op for s in steps] == RUN


def test_a_table_of_another_run_stays() -> None:
    other = ("1. Add 200 µL blocking buffer to each well.\n2. Incubate overnight at 4 °C.\n"
             "3. Flick out the buffer and dry the plate.\n")
    ops = _ops("Kit\n\n" + TABLE + "\nPlate preparation\n" + other)
    assert ops.count("read") == 1 and len(ops) > len(RUN)


def test_table_rows_count_washes_and_give_no_wait_without_a_time() -> None:
    steps = parse_protocol("ELISA\n\n" + TABLE).instrument
    washes = [s for s in steps if isinstance(s, WashStep)]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300), (3, 300)]
    assert all(s.duration_s is not None for s in steps if isinstance(s, IncubateStep))
    assert isinstance(steps[-1], ReadStep)  # "within 30 min" is no incubation before it
    assert not any(isinstance(s, DispenseStep) and "wash" in s.reagent.lower() for s in steps)


@pytest.mark.parametrize("sentence, repeats", [
    ("Pre-wash the plate twice with 400 µL wash buffer per well.", 2),
    ("Prewash the wells 3 times with 300 µL PBST.", 3),
    ("Pre-wash each well once with 350 µL of wash solution.", 1),
])
def test_a_pre_wash_is_a_wash(sentence: str, repeats: int) -> None:
    steps = parse_protocol("ELISA\n\n1. " + sentence + "\n2. Add 100 µL sample to each well.\n"
                           ).instrument
    assert isinstance(steps[0], WashStep) and steps[0].repeats == repeats
