"""A lab notebook with time stamps, struck-out text and verbless washes (issue 13):
"~~add 100 µL TMB~~" is crossed out - no step and no part of a name; "3x PBST 300 ul" is a
wash; an indented line under a stamped record is a record of its own; "100 ul/w" is per
well; a stamp is no duration and no temperature."""

from __future__ import annotations

import pytest

from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.quantities import find_volumes
from plateflow.parse.shorthand_units import unitless_shorthand
from plateflow.parse.struck import blank_struck
from plateflow.parse.time_stamps import blank_time_stamps


def _ops(text: str) -> list[tuple]:
    out = []
    for step in parse_protocol(text).instrument:
        if step.op == "dispense":
            out.append(("dispense", step.reagent, step.volume_ul))
        elif step.op == "wash":
            out.append(("wash", step.repeats, step.volume_ul, step.reagent))
        elif step.op == "incubate":
            out.append(("incubate", resolve(step.duration_s), resolve(step.temperature_c)))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("text, kept", [
    ("~~add 100 ul TMB~~ wash first", "wash first"),
    ("<del>Incubate at 37 °C</del> incubate at RT", "incubate at RT"),
    ("<s>50 µL</s> 100 µL conjugate", "100 µL conjugate"),
    ("a\u0336d\u0336d\u0336 TMB later", "TMB later"),
])
def test_struck_text_is_blanked_in_place(text, kept):
    blanked = blank_struck(text)
    assert len(blanked) == len(text)
    assert blanked.strip().lstrip("- ") == kept


def test_a_lone_pair_of_tildes_is_left_alone():
    assert blank_struck("about ~~5 min") == "about ~~5 min"


@pytest.mark.parametrize("struck", [
    "~~add 100 ul TMB~~ no, conjugate is still on",
    "<del>TMB 100 µl/well</del> (too early!)",
    "~~50 µL substrate~~",
])
def test_a_struck_step_is_no_step_and_no_part_of_a_name(struck):
    text = ("09:10 samples 100 ul/w, 1 h RT\n09:15 3x PBST 300 ul\n"
            f"10:20 added 50 ul conjugate\n      {struck}\n10:50 4x PBST\n"
            "10:55 TMB 100 ul/w, 10 min RT dark\n11:10 read 450\n")
    ops = _ops(text)
    assert [o for o in ops if o[0] == "dispense"] == [
        ("dispense", "samples", 100.0), ("dispense", "conjugate", 50.0),
        ("dispense", "TMB", 100.0)]
    assert [o[1] for o in ops if o[0] == "wash"] == [3, 4]


@pytest.mark.parametrize("line, expected", [
    ("2x PBST 300 ul (washer)", "wash 2x with PBST 300 ul"),
    ("4x TBST", "wash 4x with TBST"),
    ("3 x 250 µL PBS-T", "wash 3x 250 µL with PBS-T"),
])
def test_a_count_and_a_wash_liquid_is_a_wash(line, expected):
    assert unitless_shorthand(line).startswith(expected)


@pytest.mark.parametrize("line", ["10x PBS: 80 g NaCl per litre", "2x sample buffer",
                                  "3x conjugate", "2x wash buffer 300 µL"])
def test_a_strength_or_another_liquid_is_no_wash(line):
    assert not unitless_shorthand(line).startswith("wash")


@pytest.mark.parametrize("line, expected", [
    ("read 450/620, plate reader 2", "read 450/620 nm,"),
    ("read 405 (ref 490), file a.xlsx", "read 405 nm (reference 490 nm),"),
    ("wash 300, blot", "wash 300 µL,"),
])
def test_a_bare_number_before_a_comma_gets_its_unit(line, expected):
    assert unitless_shorthand(line).startswith(expected)


@pytest.mark.parametrize("text", ["stds 100 ul/w", "sera 50 µl/w, dup", "TMB 100ul/w"])
def test_ul_slash_w_is_per_well(text):
    assert [v.per for v in find_volumes(text)] == ["well"]


def test_an_indented_line_under_a_stamp_is_a_record_of_its_own():
    text = "09:40 sera 100 ul/w, dup\n      1 h RT on shaker 450 rpm\n"
    out = blank_time_stamps(text)
    assert len(out) == len(text)
    assert out.splitlines()[1].lstrip().startswith("- 1 h RT")


def test_an_indented_line_after_a_dangling_phrase_goes_on_with_it():
    text = "09:40 added the sera and incubated at\n      37 °C for 1 h\n"
    assert blank_time_stamps(text).splitlines()[1].lstrip().startswith("37 °C")


@pytest.mark.parametrize("text, incubations", [
    ("08:30 sera 100 ul/w\n      45 min RT\n09:20 3x PBST\n09:30 read 450\n",
     [(2700.0, 20.0)]),
    ("14:05 conjugate 50 µl/w\n      30 min 37C, shaker\n14:40 5x PBST 300 ul\n"
     "14:45 read 405\n", [(1800.0, 37.0)]),
    ("10:00 substrate 100 ul/w\n      ~15 min RT dark\n10:15 read 650\n", [(900.0, 20.0)]),
])
def test_stamps_are_no_durations_and_no_temperatures(text, incubations):
    ops = _ops(text)
    assert [o[1:] for o in ops if o[0] == "incubate"] == incubations


@pytest.mark.parametrize("text", [
    "9:05 sera 100 ul/w\n9:10 1 h RT\n10:15 4x PBST\n10:20 read 450\n",
    "8:30 - conjugate 50 µl/w, 30 min 37C\n9:05 - 3x TBST 300 ul\n9:10 - TMB 100 ul/w\n"
    "9:30 - read 650\n",
    "[7:45] samples 100 ul/w, 1 h RT\n[8:50] 5x PBST\n[9:00] substrate 100 ul/w 10 min\n"
    "[9:15] read 405\n",
])
def test_one_digit_hours_open_records_in_a_timed_notebook(text):
    ops = _ops(text)
    assert ops[0][0] == "dispense" and ":" not in ops[0][1]
    assert ops[-1] == ("read",)
    assert all(o[1] is None or o[1] < 7200 for o in ops if o[0] == "incubate")


def test_ratios_that_open_lines_are_no_clocks():
    text = ("1:10 dilution of serum in PBS\n1:20 dilution of serum in PBS\n"
            "1:40 dilution of serum in PBS\n")
    assert blank_time_stamps(text) == text


@pytest.mark.parametrize("line, expected", [
    ("coated plate out, 3x PBST 300 ul", [("wash", 3, 300.0, "PBST")]),
    ("5x PBST, TMB 100 ul/w 15 min dark", [("wash", 5, None, "PBST"),
                                           ("dispense", "TMB", 100.0)]),
    ("blocked, 2x TBS-T, sera 50 µl/w", [("wash", 2, None, "TBS-T"),
                                         ("dispense", "sera (sample)", 50.0)]),
])
def test_a_wash_shorthand_inside_a_record(line, expected):
    ops = _ops("Add 100 µL of antigen to each well.\n" + line + "\nRead at 450 nm.\n")[1:-1]
    assert [o for o in ops if o[0] != "incubate"] == expected


@pytest.mark.parametrize("text, second", [
    ("10:40 added 100 ul diluted\n      conjugate to all wells\n", "conjugate"),
    ("10:40 sera 100 ul/w (1:100)\n      no!! wrong dilution\n", "- no!!"),
    ("10:40 sera 100 ul/w\n      incubate 1 h RT\n", "- incubate"),
])
def test_a_line_under_a_stamp_is_its_own_record_only_when_it_reads_as_one(text, second):
    assert blank_time_stamps(text).splitlines()[1].lstrip().startswith(second)


@pytest.mark.parametrize("text, expected", [
    ("   ~~add TMB~~ no, wash first", "   -" + " " * 10 + " no, wash first"),
    ("Add ~~50~~ 100 µL conjugate", "Add " + " " * 6 + " 100 µL conjugate"),
    ("~~TMB 100 ul~~", " " * 14),
])
def test_a_strike_that_opens_its_line_leaves_a_bullet(text, expected):
    assert blank_struck(text) == expected


@pytest.mark.parametrize("text", [
    "Notebook 3\nPlate coated yesterday (cap Ab 2 ug/ml, 100 ul/w, 4C o/n)\n\n"
    "- 08:50 3x PBST 300 ul\n- 09:00 read 450\n",
    "Exp 9\nPlates coated the day before with 100 µl antigen per well.\n"
    "09:10 3x PBST 300 ul\n09:20 read 405\n",
    "Run 2\nplate coated earlier, 50 ul/w antigen\n- 4x TBST\n- read 450\n",
])
def test_a_plate_coated_before_the_notebook_starts_is_no_step(text):
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["wash", "read"]
    assert [s.how for s in protocol.plate_start] == ["coated"]


def test_per_well_and_weight_per_volume_are_no_polish():
    lines = "".join(f"- 0{h}:00 serum {h} 100 ul/w, 1 % (w/v) BSA, 30 min RT\n"
                    for h in range(1, 8))
    steps = parse_protocol("Notebook\n" + lines + "- 09:00 read 450\n").instrument
    assert steps[-1].op == "read"
