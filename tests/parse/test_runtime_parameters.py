"""A robot protocol with runtime parameters (parse/runtime_parameters.py): the parameters
are context, the steps that name them run at the defaults ("columns 3 to 2 +
num_sample_cols" is columns 3 to 6); with it, a robot's "3 mixes of 100 µL" is pipette
mixing, "1000 ... 15.6 ng/mL" stays inside its sentence, and a pause whose message tells
the person to read the plate is the read."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.runtime_parameters import with_parameter_defaults
from plateflow.parse.segment import segment

TABLE = """\
## Parameters
| variable   | label                   | type | default | range   |
|------------|-------------------------|------|---------|---------|
| n_cols     | Number of sample columns| int  | 3       | 1 - 10  |
| shake_rpm  | Shaking speed           | int  | 800     | 300-2000|
"""


@pytest.mark.parametrize(("defs", "step", "expected"), [
    (TABLE, "Dispenses 50 µL of buffer into columns 2 to 1 + n_cols.",
     "Dispenses 50 µL of buffer into columns 2 to 4."),
    ("Parameters: n_cols (int, default 5), shake_rpm (default 600).\n",
     "Shakes the plate for 60 s at shake_rpm.", "Shakes the plate for 60 s at 600 rpm."),
    ("- `num_strips`: default = 2\n",
     "Adds 20 µL of sample to columns 1 to num_strips * 4.",
     "Adds 20 µL of sample to columns 1 to 8."),
])
def test_a_parameter_is_read_at_its_default(defs, step, expected):
    out = with_parameter_defaults(defs + step + "\n")
    assert out.splitlines()[-1] == expected
    assert out.splitlines()[:-1] == defs.splitlines()  # the definitions stay as written


@pytest.mark.parametrize(("step", "expected"), [
    ("Adds sample column n to assay column 2 + n, for n = 1 .. n_cols.",
     "Adds sample column n to assay columns 3 to 5."),
    ("Moves row k of the source to row 1 + k for k = 0 to 2.",
     "Moves row k of the source to rows 1 to 3."),
    ("Copies source column i into column 6 + i, for i = 1 ... 3, fresh tips.",
     "Copies source column i into columns 7 to 9, fresh tips."),
])
def test_a_line_counted_by_a_loop_is_the_lines_it_runs_over(step, expected):
    assert with_parameter_defaults(TABLE + step + "\n").splitlines()[-1] == expected


@given(st.text(alphabet="abc_ 12+.\n|", max_size=200))
def test_a_text_without_defaults_comes_back_unchanged(text):
    assert with_parameter_defaults(text) == text


ROBOT = TABLE + """
## Steps
1. Distributes 100 µL of dye into columns 1 to n_cols, one tip.
2. Adds 100 µL of sample column n to assay column n, for n = 1 .. n_cols, 3 mixes of 50 µL.
3. Shakes the plate 30 s at shake_rpm.
4. Pauses with the message "Move the plate to the reader (ex 485 / em 528) and resume."
"""


def test_a_parameterised_robot_text_reads_at_the_defaults():
    protocol = parse_protocol(ROBOT)
    steps = to_bench(protocol)["instrument"]
    assert [s["op"] for s in steps] == ["dispense", "dispense", "shake", "read"]
    assert len(steps[0]["wells"]) == 24 and len(steps[1]["wells"]) == 24
    assert steps[2]["speed_rpm"] == 800.0
    assert (steps[3]["excitation_nm"], steps[3]["emission_nm"]) == (485.0, 528.0)
    assert protocol.instrument[1].mix_cycles == 3


@pytest.mark.parametrize(("line", "cycles", "volume"), [
    ("Adds 100 µL of sample to columns 3 to 6, fresh tips, 3 mixes of 100 µL after dispensing.",
     3, 100.0),
    ("Transfer 50 µL of sample into column 2 with 5 mixes of 40 µL.", 5, 40.0),
    ("Add 20 µL of reagent to each well; 4 mixing cycles of 15 µL.", 4, 15.0),
])
def test_counted_mixes_are_pipette_mixing(line, cycles, volume):
    protocol = parse_protocol(f"Robot\n\n1. {line}\n2. Incubate 10 min.\n")
    step = protocol.instrument[0]
    assert (step.mix_cycles, step.mix_volume_ul) == (cycles, volume)
    assert [s.op for s in protocol.instrument] == ["dispense", "incubate"]


@pytest.mark.parametrize("text", [
    "Add 100 µL of the standard series (column 1: 1000 ... 15.6 ng/mL) to column 1.",
    "Standards run from 500 ... 7.8 pg/mL down the column; add 50 µL each.",
    "Use the levels 1 .. 8 of the series for wells A1 .. H1.",
])
def test_an_ellipsis_between_numbers_ends_no_sentence(text):
    assert len(segment("Standards\n\n" + text).sentences) == 1


@pytest.mark.parametrize(("line", "op"), [
    ('Opens the latch and pauses with the message "Move the plate to the fluorescence '
     'reader (ex 485 / em 528) and resume to finish."', "read"),
    ('The protocol pauses with the prompt "Read the plate at 450 nm, then resume."', "read"),
    ("Pause with the message 'Seal the plate and incubate 30 min at 37 °C'.", "incubate"),
])
def test_a_pause_message_tells_the_persons_step(line, op):
    steps = to_bench(parse_protocol(f"Robot\n\n1. Adds 100 µL of sample to column 1.\n"
                                    f"2. {line}\n"))["instrument"]
    assert [s["op"] for s in steps] == ["dispense", op]


def test_a_pause_message_with_no_plate_step_adds_none():
    steps = to_bench(parse_protocol('Robot\n\n1. Adds 100 µL of sample to column 1.\n'
                                    '2. Pauses with the message "Refill the tip racks".\n'))
    assert [s["op"] for s in steps["instrument"]] == ["dispense"]


@pytest.mark.parametrize(("text", "expected"), [
    ("NUM_COLS = 6\nTransfers 50 µL from sample column i to assay column i (i = 1..NUM_COLS).\n",
     "Transfers 50 µL from sample column i to assay columns 1 to 6."),
    ("- `mix_rpm`: 1000 (default)\nAdds dye, then shakes at mix_rpm.\n",
     "Adds dye, then shakes at 1000 rpm."),
    ("SHIFT_COLS = 6\nMoves sample column k to column SHIFT_COLS + k for each k in 1 to 3.\n",
     "Moves sample column k to columns 7 to 9."),
])
def test_parameters_set_by_assignment_and_loops_in_brackets(text, expected):
    assert with_parameter_defaults(text).splitlines()[-1] == expected


FLEX = "Flex\n\n| variable | default |\n|---|---|\n| num_cols | 3 |\n\n"


@pytest.mark.parametrize(("line", "columns"), [
    ("1. Fills columns 1-num_cols with 100 µL of substrate.", 3),
    ("1. Adds 20 µL of buffer to columns 1 to num_cols - 1.", 2),
    ("1. Distributes 20 µL of buffer into columns 1 to num_cols of the assay plate.", 3),
])
def test_a_dash_before_a_parameter_is_a_range_and_a_spaced_minus_subtracts(line, columns):
    step = to_bench(parse_protocol(FLEX + line + "\n"))["instrument"][0]
    assert len(step["wells"]) == 8 * columns


def test_the_same_columns_are_the_columns_of_the_step_before():
    steps = to_bench(parse_protocol(
        FLEX + "1. Distributes 20 µL of buffer into columns 1 to num_cols.\n"
        "2. Adds 20 µL of detection reagent to the same columns.\n"))["instrument"]
    assert steps[1]["wells"] == steps[0]["wells"] and len(steps[1]["wells"]) == 24


@pytest.mark.parametrize(("call", "value"), [
    ('parameters.add_int(variable_name="sample_cols", display_name="Sample columns", '
     'default=3, minimum=1, maximum=12)', "3"),
    ("parameters.add_float(variable_name='shift_cols', display_name='Shift', default=2)", "2"),
    ('add_int(variable_name="n_cols", display_name="How many sample columns to run", '
     'description="one column per 8 samples", default=5)', "5"),
])
def test_the_robot_apis_own_definition_gives_the_default(call, value):
    name = call.split("variable_name=")[1][1:].split(call.split("variable_name=")[1][0])[0]
    out = with_parameter_defaults(f"{call}\nAdds 50 µL of buffer to columns 1 to {name}.\n")
    assert out.splitlines()[-1] == f"Adds 50 µL of buffer to columns 1 to {value}."


def test_an_ellipsis_before_a_list_number_still_ends_the_sentence():
    text = "Steps\n\nIncubate 30... 4. Add TMB to each well."
    pieces = [text[s.start:s.end] for s in segment(text).sentences]
    assert pieces[0] == "Incubate 30..." and pieces[-1] == "Add TMB to each well."


@pytest.mark.parametrize(("line", "rpm", "warned"), [
    ("Holds the plate on the Heater-Shaker at 25 °C for 5 min.", None, False),
    ("Holds the plate on the Heater-Shaker at 25 °C for 5 min at 500 rpm.", 500.0, False),
    ("Incubates on the Heater-Shaker for 10 min at 37 °C with shaking.", None, True),
])
def test_the_heater_shaker_by_name_shakes_only_when_shaking_is_said(line, rpm, warned):
    protocol = parse_protocol(f"Flex\n\n1. Adds 50 µL of buffer to columns 1-3.\n2. {line}\n")
    wait = protocol.instrument[1]
    assert wait.op == "incubate" and wait.shake_rpm == rpm
    assert any(w.startswith("shaking speed") for w in wait.warnings) is warned
