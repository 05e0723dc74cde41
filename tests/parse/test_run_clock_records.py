"""A notebook kept on the run's own clock (issue 13): "t=0", "t+15'", "T+2 h" say when a step
was done, never how long it lasted or how warm; a done mark ("✓") leaves the record a step;
the line where the timed run starts ends a preparation heading above it; "the NSB wells get
25 µL diluent" is an addition to those wells; "200 µL TMB all wells" names no liquid
"TMB all wells"."""

from __future__ import annotations

import pytest

from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.recipients import recipient_first
from plateflow.parse.time_stamps import blank_time_stamps, run_start_line


def _ops(text: str) -> list[tuple]:
    out = []
    for step in parse_protocol(text).instrument:
        if step.op == "dispense":
            out.append(("dispense", step.reagent.lower(), step.volume_ul))
        elif step.op == "wash":
            out.append(("wash", step.repeats))
        elif step.op == "incubate":
            out.append(("incubate", resolve(step.duration_s)))
        elif step.op == "read":
            out.append(("read", step.wavelength_nm))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("line, rest", [
    ("t+15'   100 µL TMB to all wells", "100 µL TMB to all wells"),
    ("T+2 h: read at 450 nm", "read at 450 nm"),
    ("t=0 (09:15)  50 µl samples into the wells", "50 µl samples into the wells"),
    ("t+20'→t+50'  incubate 30 min at RT", "incubate 30 min at RT"),
    ("t + 5 min - wash 3x", "wash 3x"),
])
def test_relative_stamps_are_blanked_in_place(line, rest):
    blanked = blank_time_stamps(line)
    assert len(blanked) == len(line)
    assert blanked.strip(" -") == rest


@pytest.mark.parametrize("line", ["T=37 °C for the whole run", "T = 25 ºC while reading",
                                  "Total 96 wells"])
def test_a_temperature_or_a_word_is_no_run_clock(line):
    assert run_start_line(f"Notes\n{line}\n") is None


def test_the_run_starts_on_its_first_clocked_line():
    assert run_start_line("prep:\n- thaw\n\nt=0 add samples\nt+5' wash\n") == 4
    assert run_start_line("Add 50 µL\nRead\n") is None


@pytest.mark.parametrize("mark", ["✓", "✔", "☑"])
def test_done_marks_leave_the_record_a_step(mark):
    text = (f"- 100 µL substrate into all wells   {mark}\n- 15 min RT in the dark   {mark}\n"
            f"- 50 µL stop solution every well {mark}\n- read 450 nm {mark}\n")
    assert _ops(text) == [("dispense", "substrate", 100.0), ("incubate", 900),
                          ("dispense", "stop solution", 50.0), ("read", 450.0)]


@pytest.mark.parametrize("prep_heading, clock", [
    ("prep (bench):", "t=0"), ("Preparation:", "T+0'"), ("prep", "t=0 (08:40)")])
def test_a_timed_run_ends_the_preparation_heading(prep_heading, clock):
    text = (f"Notebook p. 12\n\n{prep_heading}\n - buffer 1x: 50 mL 20x + 950 mL water\n"
            f" - samples thawed on ice\nplate: coated, 2 strips\n\n"
            f"{clock}   50 µL samples into wells\n"
            f"t+60'   wash 3× 300 µL\n"
            f"t+65'   100 µL TMB all wells\n"
            f"t+85'   read 450 nm\n")
    ops = _ops(text)
    assert ("dispense", "samples", 50.0) in ops[:1]
    assert ops[1:] == [("wash", 3), ("dispense", "tmb", 100.0), ("read", 450.0)]


@pytest.mark.parametrize("text, expected", [
    ("NSB wells get 25 µL assay diluent", "Add 25 µL assay diluent to the NSB wells."),
    ("The blank wells receive 100 µL of buffer.", "Add 100 µL of buffer to the blank wells."),
    ("columns 11-12 are given 50 µl diluent", "Add 50 µl diluent to the columns 11-12."),
    ("25 µL samples into wells; the zero wells get 25 µL diluent",
     "25 µL samples into wells; Add 25 µL diluent to the zero wells."),
])
def test_wells_as_the_subject_of_an_addition(text, expected):
    assert recipient_first(text) == expected


@pytest.mark.parametrize("text", ["The wells get dry if left open.", "Each well takes about "
                                  "a minute to fill.", "Add 100 µL to each well."])
def test_no_quantity_received_is_no_addition(text):
    assert recipient_first(text) == text


@pytest.mark.parametrize("line, name", [
    ("- 200 µL TMB all wells", "tmb"), ("- 100 µl stop solution every well", "stop solution"),
    ("- 50 uL conjugate each well", "conjugate")])
def test_a_bare_all_wells_is_the_target(line, name):
    steps = _ops(f"- 50 µL samples into wells\n{line}\n- read 450 nm\n")
    assert steps[1][:2] == ("dispense", name)


def test_the_nsb_wells_get_a_second_addition():
    ops = _ops("- 25 µL samples into wells; NSB wells get 25 µL assay diluent\n"
               "- incubate 1 h RT\n- read 450 nm\n")
    assert ops[0] == ("dispense", "samples", 25.0)
    assert ops[1][0] == "dispense" and ops[1][1].startswith("assay diluent")


@pytest.mark.parametrize("line, rest", [
    ("T+2h05   100 ul biotin-Ab all wells", "100 ul biotin-Ab all wells"),
    ("[t+3h05] washed 3x", "washed 3x"),
    ("t+1 h 30   read at 450 nm", "read at 450 nm"),
    ("(T+45')  50 µL stop", "50 µL stop"),
])
def test_hours_and_minutes_and_brackets_of_a_run_clock(line, rest):
    assert blank_time_stamps(line).strip(" -") == rest


@pytest.mark.parametrize("first", ["added 100 ul standards and samples, dup",
                                   "100 µl samples added, trip",
                                   "added 100 ul TMB"])
def test_the_first_clocked_record_is_plate_work(first):
    text = (f"Run 4, IL-10\n\nsetup:\n * wash buffer from 25x stock\n\n"
            f"T=0      {first}\nT+2h     washed 3x 350 ul\nT+2h05   read 450\n")
    steps = parse_protocol(text).instrument
    assert [s.op for s in steps] == ["dispense", "wash", "read"]
    assert steps[0].volume_ul == 100.0 and "dup" not in steps[0].reagent
