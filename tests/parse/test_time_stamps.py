"""Clock times in notebook text are when a step was done: never part of a liquid's name, never a
duration; a clock interval is the time it spans (plateflow/parse/time_stamps.py)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from plateflow.parse import parse_protocol
from plateflow.parse.time_stamps import blank_time_stamps

BEFORE = "Add 100 µL of sample to each well.\nIncubate 1 h.\n"


def plate_steps(text: str) -> list[tuple]:
    out = []
    for step in parse_protocol(text).instrument:
        if step.op == "dispense":
            out.append(("dispense", step.reagent.split(" (")[0], step.volume_ul))
        elif step.op == "incubate":
            out.append(("incubate", step.duration_s))
        elif step.op == "wash":
            out.append(("wash", step.repeats))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("stamp", ["12:55", "12:55 -", "[12:55]", "t=0", "t = 15 min", "9:05 am",
                                   "- 12:55"])
def test_a_stamp_is_no_part_of_the_liquid(stamp):
    found = plate_steps(BEFORE + f"{stamp} Goat anti-mouse IgG-HRP added, 100 µL per well\n"
                        "Read at 450 nm.\n")
    assert found[2] == ("dispense", "Goat anti-mouse IgG-HRP", 100)
    assert ("incubate", 755) not in found and len(found) == 4


def test_a_timed_notebook_page():
    text = ("10:40 - coated plate with 100 µl antigen per well, 2 h 37 °C\n"
            "12:45 washed 3 times with PBS-T\n"
            "12:50 100 µl sera added per well\n"
            "13:55 incubated 1 h at 37 °C\n"
            "t=0 TMB added (100 µl/well)\n"
            "t=15 min stop solution 50 µL per well\n"
            "14:20 read at 450 nm\n")
    assert plate_steps(text) == [
        ("dispense", "antigen", 100), ("incubate", 7200), ("wash", 3),
        ("dispense", "sera", 100), ("incubate", 3600), ("dispense", "TMB", 100),
        ("dispense", "stop solution", 50), ("read",)]


@pytest.mark.parametrize("text, seconds", [
    ("Incubate at 37 °C from 10:15 to 11:45.", 5400),
    ("Leave the plate on the bench from 9:00 until 9:30.", 1800),
    ("Incubate from 13:10-14:10 at room temperature.", 3600),
])
def test_a_clock_interval_is_its_duration(text, seconds):
    found = plate_steps(BEFORE.replace("Incubate 1 h.\n", "") + text + "\nRead at 450 nm.\n")
    assert ("incubate", seconds) in found


@pytest.mark.parametrize("text", [
    "1:50 dilution of the serum in PBS\n",  # a ratio, not a clock
    "12.50 µL of conjugate per well\n",  # a volume
    "Dilute the antibody 1:1000.\n",
    "Incubate from 23:30 to 00:30.\n",  # over midnight: left as written
])
def test_no_stamp(text):
    assert blank_time_stamps(text) == text


def test_offsets_and_lines_are_kept():
    text = "12:55 Goat anti-mouse IgG-HRP added\nt=0 TMB added\n"
    out = blank_time_stamps(text)
    assert len(out) == len(text) and out.count("\n") == text.count("\n")
    assert out.index("Goat") == text.index("Goat") and out.index("TMB") == text.index("TMB")


_LINE = st.one_of(
    st.text(alphabet="0123456789:t= -[]()amph.µLl\n", max_size=40),
    st.sampled_from(["12:55 TMB added", "t=0 stop", "9:05 am read", "1:50 in PBS", "[08:30]",
                     "Incubate from 10:15 to 11:45.", "from 9:00 until 9:01", "from 1:00-23:59"]))


@given(st.lists(_LINE, max_size=8))
def test_blanking_keeps_every_line_and_its_length(lines):
    text = "\n".join(lines)
    out = blank_time_stamps(text)
    assert len(out) == len(text)
    assert [len(x) for x in out.split("\n")] == [len(x) for x in text.split("\n")]


@pytest.mark.parametrize("line, seconds", [
    ("01:30 h incubation at room temperature.", 5400),
    ("Incubate 00:15 h in the dark.", 900),
    ("Inkubation 01:00 h bei Raumtemperatur.", 3600),
    ("Shake the plate for 0:45 hrs.", 2700),
    ("Develop for 05:30 min.", 330),
    ("00:20 h incubación a temperatura ambiente.", 1200),
])
def test_a_clock_reading_with_its_unit_is_a_duration(line, seconds):
    found = plate_steps(BEFORE + "Add 100 µL of TMB to each well.\n" + line + "\nRead at 450 nm.\n")
    assert ("incubate", seconds) in found, found


@pytest.mark.parametrize("line", ["10:40 h washed 3 times", "09:15 h 100 µL TMB added",
                                  "13:05 h - plate read"])
def test_a_clock_with_h_before_a_record_stays_a_stamp(line):
    # what follows is what was done, not what lasted: the clock is when
    assert blank_time_stamps(line).lstrip("- ").startswith(line.split(" h ", 1)[1].lstrip("- "))
    assert all(step[0] != "incubate" or step[1] == 3600
               for step in plate_steps(BEFORE + line + "\n"))


def test_a_ratio_or_a_deadline_is_no_clock_duration():
    from plateflow.parse.durations import find_durations

    assert find_durations("dilute 1:50 in PBS") == []
    assert find_durations("read within 00:30 h of stopping") == []
    assert find_durations("at 10:30 the plate was read") == []
