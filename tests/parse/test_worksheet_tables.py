"""A LIMS worksheet or worklist print ("STEP  FIELD CODES  INSTRUCTION", "STEP  INSTRUCTION
VALUE  INIT"): each step once, in words; the field codes restate it for the machine (no
second incubation), the step ID is no part of a liquid's name, a wrapped line stays with its
step, the value column goes with its instruction, a record ("RES: ...", "DEV-7: ...") is no
step, and a step printed as not performed is not done."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.worksheet_tables import worksheet_tables_as_items

CODED = (
    "WORKLIST PRINT  method ABC-12\n"
    "-------------------------------------------------------------------------\n"
    "STEP   FIELD CODES                      INSTRUCTION\n"
    "-------------------------------------------------------------------------\n"
    "W10 [x] DEV=DSP-1; VOL=25                 Dispenser: add 25 µL cell suspension\n"
    "        WELLS=A01:H12                     to every well of the plate.\n"
    "W20 [x] DEV=INC-2; T=18h; TEMP=37         Incubate 18 h at 37 °C.\n"
    "                                          RES: plates in at 16:05\n"
    "W30 [x] DEV=DSP-1; VOL=25                 Dispenser: add 25 µL detection\n"
    "        WELLS=A01:H12                     reagent to every well.\n"
    "W40 [!] DEV=INC-2; T=20min; TEMP=25       Incubate 20 min at 25 °C. DEV-7: plates\n"
    "                                          read after 35 min (queue).\n"
    "W50 [x] DEV=RDR-3; MODE=LUM               Read luminescence.\n"
    "-------------------------------------------------------------------------\n"
)

VALUED = (
    "WORKSHEET  batch 77\n"
    "STEP    INSTRUCTION                              VALUE           INIT   TIME\n"
    "------  ---------------------------------------  --------------  -----  -----\n"
    "P.10    Add substrate buffer to all wells         40 uL           [  ]   [  ]\n"
    "P.20    (ONLY IF FLAG = Y) add quench dye         15 uL           [N/A]  [  ]\n"
    "        to all wells                              NOT PERFORMED\n"
    "P.30    Incubate, incubator IN-4                  30 min, 37 C    [  ]   [  ]\n"
    "P.40    Add stop reagent to all wells             40 uL           [  ]   [  ]\n"
    "P.50    Read absorbance at 405 nm                 top read        [  ]   [  ]\n"
    "------  ---------------------------------------  --------------  -----  -----\n"
)

CHECKED = (
    "Run record - kinase plate\n"
    "No.   Action                                  Setting            Done\n"
    "K-01  Pipette enzyme mix into each well       10 uL              [x]\n"
    "K-02  Add ATP solution to each well and       10 uL              [x]\n"
    "      start the timer\n"
    "K-03  Incubate the plate                      45 min, RT         [x]\n"
    "      Result: 47 min measured\n"
    "K-04  Add detection reagent to each well      20 uL              [x]\n"
    "K-05  Read luminescence                       0.5 s per well     [x]\n"
)


@pytest.mark.parametrize("text, kinds", [
    (CODED, [DispenseStep, IncubateStep, DispenseStep, IncubateStep, ReadStep]),
    (VALUED, [DispenseStep, IncubateStep, DispenseStep, ReadStep]),
    (CHECKED, [DispenseStep, DispenseStep, IncubateStep, DispenseStep, ReadStep]),
])
def test_each_step_of_a_worksheet_is_one_step(text, kinds):
    assert [type(s) for s in parse_protocol(text).instrument] == kinds


@pytest.mark.parametrize("text, waits, volumes", [
    (CODED, [64800, 1200], [25, 25]),
    (VALUED, [1800], [40, 40]),
    (CHECKED, [2700], [10, 10, 20]),
])
def test_codes_records_and_values_give_the_steps_their_numbers(text, waits, volumes):
    steps = parse_protocol(text).instrument
    assert [resolve(s.duration_s) for s in steps if isinstance(s, IncubateStep)] == waits
    assert [s.volume_ul for s in steps if isinstance(s, DispenseStep)] == volumes


@pytest.mark.parametrize("text", [CODED, VALUED, CHECKED])
def test_no_step_id_or_code_is_in_a_liquid(text):
    steps = parse_protocol(text).instrument
    names = " ".join(str(s.reagent) for s in steps if isinstance(s, DispenseStep))
    assert not any(code in names for code in ("W10", "W30", "P.10", "P.40", "K-0", "VOL="))


@pytest.mark.parametrize("text", [CODED, VALUED, CHECKED])
def test_a_worksheet_keeps_its_lines(text):
    assert worksheet_tables_as_items(text).count("\n") == text.count("\n")


@pytest.mark.parametrize("text", [
    "Step   Action                 Volume        Time\n"
    "1      Add substrate          50 uL         -\n",
    "STEP 1: add 50 uL of substrate.  INIT: JD\n",
    "No.  Description of the kit  Done\n",
])
def test_other_tables_are_left_alone(text):
    assert worksheet_tables_as_items(text) == text
