"""Terse notebook shorthand (issue 13): a count before the wash verb, numbers whose unit the
step's kind fixes, conditions that are no part of a liquid's name, "stop" that ends an
activity, hedged shorthand times (parse/shorthand_units.py, parse/name_conditions.py,
parse/stop_objects.py, parse/durations.py)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.model.quantities import Range
from plateflow.parse import parse_protocol
from plateflow.parse.name_conditions import strip_conditions
from plateflow.parse.quantities import find_durations
from plateflow.parse.shorthand_units import unitless_shorthand

BEFORE = "Add 100 µL of sample to each well.\nIncubate 1 h.\n"
AFTER = "\nAdd 100 µL TMB to each well.\nRead at 450 nm.\n"


def middle(lines: str) -> list:
    """The instrument steps that ``lines`` give between a fixed opening and close."""
    steps = parse_protocol(BEFORE + lines + AFTER).instrument
    return steps[2:-2]


# --- 1. a count before the wash verb --------------------------------------------------------

@pytest.mark.parametrize("line, repeats, volume", [
    ("3x wash 250", 3, 250.0),
    ("4 x wash", 4, None),
    ("2× rinse PBS", 2, None),
    ("5x wash 350 !!", 5, 350.0),
    ("6X washes with 200 µL TBST", 6, 200.0),
    ("x3 wash 300", 3, 300.0),
])
def test_a_count_before_the_wash_verb_is_its_repeat_count(line, repeats, volume):
    steps = middle(line)
    assert [s.op for s in steps] == ["wash"], steps
    assert steps[0].repeats == repeats and steps[0].volume_ul == volume


def test_a_fronted_count_line_is_its_own_step_not_the_previous_lines_tail():
    # a long shorthand line before it must not swallow "4x wash" as its wrapped continuation
    steps = middle("conj Ab 1:2000 -> 50 ng/ml, 100ul -> 1h RT, plate sealed\n4x wash\n"
                   "HRP 100ul 30 min")
    assert [s.op for s in steps] == ["dispense", "incubate", "wash", "dispense", "incubate"]
    assert steps[2].repeats == 4


@pytest.mark.parametrize("text", [
    "1x wash buffer: 50 mL concentrate in 950 mL water",
    "10x wash solution is supplied in the kit",
    "2x wash buffer 300 µL",
])
def test_a_strength_before_wash_buffer_is_no_count(text):
    assert unitless_shorthand(text) == text


def test_flick_plus_wash_is_the_wash():
    for line in ("flick + 3x wash 300 TBST", "decant + wash 2x 250", "aspirate + 4 x wash 300"):
        steps = middle(line)
        washes = [s for s in steps if s.op == "wash"]
        assert len(washes) == 1 and washes[0].volume_ul in {300.0, 250.0}, (line, steps)


def test_plus_between_two_liquids_stays_one_name():
    steps = middle("std + smp 50ul, 2h RT")
    assert steps[0].op == "dispense" and "+" in steps[0].reagent


@settings(max_examples=25, deadline=None)
@given(n=st.integers(2, 20), volume=st.integers(50, 1000), fronted=st.booleans())
def test_any_counted_terse_wash_reads_count_and_volume(n, volume, fronted):
    line = f"{n}x wash {volume}" if fronted else f"wash {n}x {volume}"
    steps = middle(line)
    assert [(s.op, s.repeats, s.volume_ul) for s in steps] == [("wash", n, float(volume))]


# --- 2. numbers whose unit the step's kind fixes --------------------------------------------

@pytest.mark.parametrize("line, volume", [
    ("wash 400 TBST", 400.0),
    ("rinse 2x 200", 200.0),
    ("wash 3 times 300 PBS-T", 300.0),
    ("wash 3x 20", None),  # 20 µL is no wash volume: left unread, not guessed
    ("wash 3x 2000", None),
])
def test_a_bare_number_after_a_wash_is_its_volume_when_in_range(line, volume):
    steps = middle(line)
    assert [s.op for s in steps] == ["wash"] and steps[0].volume_ul == volume


@pytest.mark.parametrize("line, wavelength, reference", [
    ("read 450/540", 450.0, [540.0]),
    ("measure 405/490 (Tecan)", 405.0, [490.0]),
    ("read 492 (ref 620)", 492.0, [620.0]),
    ("read at 450 (reference 570)", 450.0, [570.0]),
    ("read OD 405", 405.0, []),
    ("Absorbance 492/620", 492.0, [620.0]),
])
def test_bare_numbers_after_a_read_are_wavelengths(line, wavelength, reference):
    steps = parse_protocol(BEFORE + "Add 100 µL TMB to each well.\n" + line + "\n").instrument
    read = steps[-1]
    assert read.op == "read" and read.wavelength_nm == wavelength
    assert list(read.reference_nm) == reference


@pytest.mark.parametrize("text", ["read 1200", "read 100 (ref 200)", "read 384 wells",
                                  "read 450 nm", "measure 3 plates"])
def test_no_unit_is_given_out_of_range_or_where_one_is_written(text):
    assert unitless_shorthand(text) == text


# --- 3. conditions are no part of a liquid's name ----------------------------------------

@pytest.mark.parametrize("line, name, seconds", [
    ("blk 1h RT 200ul 3% milk/TBS", "3% milk/TBS", 3600.0),
    ("coat 30' 37C 100 µl antigen", "antigen", 1800.0),
    ("block 2 h RT 250 µL casein", "casein", 7200.0),
])
def test_durations_and_temperatures_do_not_open_a_reagent_name(line, name, seconds):
    steps = middle(line)
    assert [s.op for s in steps] == ["dispense", "incubate"], steps
    assert steps[0].reagent == name
    assert steps[1].duration_s == seconds


@pytest.mark.parametrize("phrase, name", [
    ("o/n 4C", ""),
    ("overnight at 4 °C PBS", "PBS"),
    ("PBS 37C 30 min", "PBS"),
    ("1 hr r.t. conjugate", "conjugate"),
    ("2 M H2SO4", "2 M H2SO4"),
    ("Anti-IgG 1:1000", "Anti-IgG 1:1000"),
])
def test_strip_conditions(phrase, name):
    assert strip_conditions(phrase) == name


@pytest.mark.parametrize("prep, name", [
    ("antigen 1:500 in carbonate buffer -> 2 ug/ml", "antigen"),
    ("capture mAb 1:250 in PBS", "capture mAb"),
    ("OVA 1:1000 in coating buffer", "OVA"),
])
def test_an_unnamed_terse_coat_uses_the_liquid_prepared_just_before(prep, name):
    steps = parse_protocol(f"{prep}\ncoat o/n 4C 50ul\n3x wash 300\nTMB 100 ul 15 min\n"
                           "read 450\n").instrument
    assert steps[0].op == "dispense" and steps[0].reagent == name
    assert steps[1].op == "incubate" and steps[1].temperature_c == 4.0


def test_an_unnamed_terse_coat_without_a_preparation_says_so():
    protocol = parse_protocol("coat o/n 4C 50ul\n3x wash 300\nTMB 100 ul 15 min\nread 450\n")
    assert protocol.instrument[0].reagent == "coating solution"
    assert "o/n" not in protocol.instrument[0].reagent


def test_a_prepared_standard_is_no_coating_liquid():
    steps = parse_protocol("std 1:2 in diluent x7\ncoat o/n 4C 50ul\n3x wash 300\n"
                           "TMB 100 ul 15 min\nread 450\n").instrument
    assert steps[0].reagent == "coating solution"


# --- 4. stop shaking is no stop solution ------------------------------------------------------

@pytest.mark.parametrize("lines", [
    "Shaker: 600 rpm, 45 min. Stop shaking.",
    "Shake 10 min at 300 rpm, then stop the shaker.",
    "Incubate 20 min; stop the timer.",
    "Incubate 30 min on the rocker. Stop rocking.",
])
def test_stopping_an_activity_adds_no_stop_solution(lines):
    steps = middle(lines)
    assert all(s.op != "dispense" for s in steps), steps
    assert any(s.op in {"incubate", "shake"} for s in steps)


@pytest.mark.parametrize("line", [
    "Stop the reaction with 50 µL 1 M HCl.",
    "Stop the incubation by adding 50 µL acid.",
    "stop 50ul 2N H2SO4",
])
def test_a_stop_that_adds_liquid_is_still_a_dispense(line):
    steps = middle(line)
    assert [s.op for s in steps] == ["dispense"] and steps[0].volume_ul == 50.0


# --- 5. hedged shorthand times ----------------------------------------------------------------

@pytest.mark.parametrize("text, nominal", [
    ("~15'", 900.0),
    ("ca. 20'", 1200.0),
    ("~10’", 600.0),
    ("c. 20 min", 1200.0),
    ("15' (approx.)", 900.0),
    ("30 min or so", 1800.0),
])
def test_hedged_shorthand_times_are_ranges(text, nominal):
    hit = find_durations(text)[0]
    assert isinstance(hit.value, Range) and hit.value.nominal == nominal
    assert hit.value.min < nominal < hit.value.max


@pytest.mark.parametrize("text", ["15'", "20 min.", "5 min. Approx. 100 µL follows"])
def test_a_plain_time_stays_exact(text):
    assert find_durations(text)[0].value in {900.0, 1200.0, 300.0}


def test_a_hedged_terse_substrate_wait_is_hedged_in_the_protocol():
    steps = middle("substrate 100ul ca. 20' dark")
    assert steps[1].op == "incubate" and isinstance(steps[1].duration_s, Range)


# --- what a terse note's neighbours must not do ---------------------------------------------

@pytest.mark.parametrize("text", [
    "detection Ab 1:500 in diluent\nblk 1h RT 200ul\n",
    "Dilute the capture antibody in PBS.\nBlock with 200 ul for 1 h.\n",
    "conj 1:2000 in PBS\nstop 50 ul\n",
])
def test_a_block_or_stop_naming_no_liquid_is_no_use_of_the_prepared_one(text):
    first = parse_protocol("coat 100 ul antigen o/n 4C\n" + text + "read 450\n").instrument
    added = [s for s in first if s.op == "dispense"][1]
    assert added.reagent in {"blocking buffer", "stop solution"}, added


@pytest.mark.parametrize("text, ops", [
    ("blk 200 ul\nstop 50 ul\nread 450\n", ["dispense", "dispense", "read"]),
    ("TMB 100 ul per well\nwait 15 min\nstop 50 ul\nread 450\n",
     ["dispense", "incubate", "dispense", "read"]),
    ("Add 100 ul TMB to each well\nstop 50 ul\nread 450\n", ["dispense", "dispense", "read"]),
])
def test_a_terse_line_after_a_volume_or_well_is_its_own_step(text, ops):
    assert [s.op for s in parse_protocol(text).instrument] == ops


def test_a_wrapped_line_after_a_volume_still_joins():
    steps = parse_protocol("Add 100 ul\nwash buffer to each well.\nRead at 450 nm.\n").instrument
    assert [s.op for s in steps] == ["dispense", "read"] and steps[0].reagent == "wash buffer"
