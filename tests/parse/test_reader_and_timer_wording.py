"""Wordings a blind set of protocols showed the parser missing, each as a class of its own:
timers written hh:mm:ss, a loop back to an earlier step, a reference wavelength said in a
sentence of its own, "it" for the plate, and a plate put into the reader before its read."""

from __future__ import annotations

import pytest

from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol

ADD = "1. Add 100 µL of substrate to each well.\n"


def steps(text: str) -> list:
    return list(parse_protocol(text).instrument)


def ops(text: str) -> list[str]:
    return [step.op for step in steps(text)]


@pytest.mark.parametrize(("line", "seconds"), [
    ("2. Incubate 01:00:00 at room temperature.", 3600),
    ("2. Incubate   00:20:00   at   Room temperature, in the dark", 1200),
    ("2. Leave the plate for 0:45:30.", 2730),
    ("2. Incubate for 00:30:00, then read.", 1800),
])
def test_a_timer_of_hours_minutes_and_seconds_is_the_wait(line, seconds):
    waits = [s for s in steps(ADD + line + "\n3. Read at 450 nm.\n") if s.op == "incubate"]
    assert [w.duration_s for w in waits] == [seconds]


def test_a_time_of_day_is_no_timer():
    text = ADD + "2. Start the timer at 14:30:00 and incubate for 1 h.\n3. Read at 450 nm.\n"
    assert [s.duration_s for s in steps(text) if s.op == "incubate"] == [3600]


WASH_LIST = ("1. Add 100 µL of sample to each well and incubate 1 h.\n"
             "2. Wash 3 times with 300 µL wash buffer.\n"
             "3. Add 100 µL of conjugate to each well and incubate 30 min.\n"
             "4. {jump}\n"
             "5. Add 100 µL of TMB and read at 650 nm.\n")


@pytest.mark.parametrize("jump", ["Go to step #2 (wash).", "Go back to step 2.",
                                  "Return to step 2."])
def test_going_back_to_a_step_runs_it_again(jump):
    washes = [s for s in steps(WASH_LIST.format(jump=jump)) if s.op == "wash"]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300), (3, 300)]


def test_going_to_a_later_step_adds_nothing():
    found = ops(WASH_LIST.format(jump="Proceed to step 5."))
    assert found.count("wash") == 1


@pytest.mark.parametrize("remark", [
    "Set the wavelength correction to 540 nm.",
    "Use 570 nm as the reference wavelength.",
    "Wavelength correction: 620 nm.",
    "Correct with a reference reading at 630 nm.",
])
def test_a_reference_said_alone_is_the_reference_of_the_read(remark):
    text = ("1. Add 50 µL of stop solution to each well.\n"
            f"2. Read the plate at 450 nm.\n   {remark}\n")
    reads = [s for s in steps(text) if s.op == "read"]
    assert len(reads) == 1 and reads[0].wavelength_nm == 450
    assert len(reads[0].reference_nm) == 1 and 530 <= reads[0].reference_nm[0] <= 630


def test_a_background_read_stays_a_read():
    text = ("1. Add 50 µL of reagent to each well.\n"
            "2. Read background absorbance at 540 nm.\n"
            "3. Add 30 µL of dye to each well.\n4. Read absorbance at 540 nm.\n")
    assert ops(text) == ["dispense", "read", "dispense", "read"]


@pytest.mark.parametrize(("line", "seconds", "celsius"), [
    ("Take the plate out of the incubator and let it equilibrate at room temperature for "
     "30 minutes.", 1800, 20),
    ("Remove the plates from the fridge and leave them 20 min at RT.", 1200, 20),
    ("Put the plate into the reader and pre-warm it for 5 min at 37 °C.", 300, 37),
])
def test_it_is_the_plate_when_the_sentence_named_it(line, seconds, celsius):
    found = steps(f"1. Add 100 µL of reagent to each well.\n2. {line}\n3. Read luminescence.\n")
    waits = [s for s in found if s.op == "incubate"]
    assert [(w.duration_s, resolve(w.temperature_c)) for w in waits] == [(seconds, celsius)]
    assert [s.op for s in found].count("read") == 1


def test_it_without_a_time_is_no_wait():
    text = ("Take a blocked plate out of the fridge and let it warm up on the bench.\n"
            "Add 100 µL of sample to each well and incubate 1 h.\nRead at 405 nm.\n")
    assert ops(text) == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("placing", [
    "Put the plate into the reader and pre-warm it for 5 min at 37 °C.",
    "Place the plate in the reader and let it warm to 37 °C for 10 min.",
    "Load the plate into the plate reader and shake for 5 s.",
])
def test_a_plate_put_into_the_reader_before_its_read_is_one_read(placing):
    found = ops(f"1. Add 100 µL of reagent to each well.\n2. {placing}\n"
                "3. Read fluorescence at ex 485 nm / em 535 nm.\n")
    assert found.count("read") == 1 and found[-1] == "read"


def test_a_plate_put_into_the_reader_with_no_read_after_is_the_read():
    assert ops("1. Add 100 µL of reagent to each well.\n2. Place the plate in the reader.\n") \
        == ["dispense", "read"]


@pytest.mark.parametrize(("item", "op", "count"), [
    ("2. Blocking. Flick out the coating solution, add 200 µL of blocking buffer per well and "
     "incubate 2 h.", "dispense", 1),
    ("2. Washing. Flick out the liquid and wash the plate three times with 300 µL of PBS-T.",
     "wash", 1),
    ("2. Detection. Empty the wells, then add 100 µL of detection antibody to each well.",
     "dispense", 1),
])
def test_a_run_in_label_before_an_emptying_and_its_detail_is_one_step(item, op, count):
    text = f"1. Add 100 µL of antigen to each well and incubate 1 h.\n{item}\n3. Read at 450 nm.\n"
    found = steps(text)[1:]
    assert [s.op for s in found].count(op) == count
    if op == "wash":
        assert [s.repeats for s in found if s.op == "wash"] == [3]


@pytest.mark.parametrize(("line", "seconds"), [
    ("Incubate at room temperature until colour develops, max 30 min (approximately "
     "15-20 minutes is usually enough).", 1800),
    ("Incubate until colour develops, max. 30 min.", 1800),
    ("Leave the plate until the top standard is dark blue (10-20 min).", 600),
])
def test_a_wait_until_a_colour_takes_the_time_it_comes_with(line, seconds):
    found = steps(f"1. Add 100 µL of TMB to each well.\n2. {line}\n3. Read at 650 nm.\n")
    waits = [s for s in found if s.op == "incubate"]
    assert len(waits) == 1 and waits[0].duration_s is not None
    duration = waits[0].duration_s
    low = duration.min if hasattr(duration, "min") else duration
    assert low == seconds
    assert any("the robot waits the time it gives" in w for w in waits[0].warnings)


@pytest.mark.parametrize(("line", "liquid", "wells"), [
    ("Fill the outer wells (rows A and H, columns 1 and 12) with 200 µL sterile PBS.",
     "sterile PBS", 36),
    ("Fill wells A1-A12 with 150 µL water.", "water", 12),
    ("Top up B2-G11 with 50 µL of medium.", "medium", 60),
    ("Fill the edge wells with 200 µL medium to limit evaporation.", "medium", 36),
])
def test_a_fill_of_named_wells_adds_the_liquid_after_with(line, liquid, wells):
    found = steps(f"1. Add 100 µL of cells to each well.\n2. {line}\n3. Read at 450 nm.\n")
    fill = found[1]
    assert fill.op == "dispense" and fill.reagent.split(" (")[0] == liquid
    assert len(fill.target if isinstance(fill.target, list) else []) == wells


@pytest.mark.parametrize("sub", [
    "     11.1 Incubate   00:20:00   at   Room temperature\n     Note: keep the plate dark.",
    "     11.1 Dilute 1:100 and incubate 20 min\n     Note: keep the plate dark.",
    "     11.1 Incubate 00:20:00 at RT\n     Tip: use a timer.",
])
def test_a_clock_or_ratio_colon_makes_no_key_value_block(sub):
    """A timer's colon ("00:20:00") read as "key: value" folded the sub-step and the note under
    it into one table-like block, and the wait lost its time."""
    text = f"11   Add 100 µL of HRP to each well.\n{sub}\n12   Read at 450 nm.\n"
    waits = [s for s in steps(text) if s.op == "incubate"]
    assert [w.duration_s for w in waits] == [1200]


@pytest.mark.parametrize("line", [
    "The P300 multi-channel adds 90 µL of TE to every well of columns 3-6.",
    "The multichannel pipette dispenses 90 µL of TE to each well.",
    "Injector 1 dispenses 90 µL of TE into each well.",
    "The left pipette then adds 90 µL of TE to each well.",
])
def test_a_robot_part_as_the_subject_dispenses(line):
    found = steps(f"Procedure\n1. {line}\n2. Read absorbance at 450 nm.\n")
    assert [(s.op, s.reagent, s.volume_ul) for s in found[:1]] == [("dispense", "TE", 90)]


def test_a_pipette_verb_is_no_subject():
    found = steps("Procedure\n1. Pipette 50 µL of buffer into each well.\n2. Read at 450 nm.\n")
    assert (found[0].op, found[0].reagent) == ("dispense", "buffer")


@pytest.mark.parametrize("line", [
    "Remove the growth medium from the wells by gentle aspiration.",
    "Remove the medium from the wells.",
    "Aspirate the culture medium from each well.",
])
def test_emptying_the_medium_from_the_wells_is_plate_work_before_any_addition(line):
    found = steps(f"Procedure\n1. {line}\n2. Add 20 µL of lysis buffer to each well.\n"
                  "3. Read luminescence.\n")
    assert [s.op for s in found] == ["remove", "dispense", "read"]
