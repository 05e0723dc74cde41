"""An INI-style method file is read section by section: a step section's kind comes from its
"Action=" key or its own name ("[Read1]"), its parameters from config_steps' keys, a bare
number in the unit a header comment declares; bench sections are preparation and comment
lines (a commented-out section among them) are no steps."""

from __future__ import annotations

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.ini_methods import ini_methods_as_sentences


def _bench(text: str) -> dict:
    return to_bench(parse_protocol(text))  # {"instrument": [...]}, the benchmark's fields


ELISA = """\
# tmb_develop.ini   exported by the washer/dispenser software
# all times in seconds; volumes in uL

[Plate]
Format=96 flat, coated
Operator=ab

[Step1]
Type=Wash
Cycles=3
Vol=300
Buffer=PBS-Tween 0.05%

[Step2]
Type=Add
Liquid=TMB substrate      ; bring to room temperature first
Vol=100

[Step3]
Type=Incubate
Duration=900
Comment=protect from light

[Step4]
Type=Add
Liquid=1 M sulfuric acid stop solution
Vol=100

[Step5]
Type=Read
Wavelength=450
Ref=570
"""


def test_step_sections_named_by_a_type_key_with_declared_seconds() -> None:
    steps = _bench(ELISA)["instrument"]
    assert [s["op"] for s in steps] == ["wash", "dispense", "incubate", "dispense", "read"]
    assert (steps[0]["repeats"], steps[0]["volume_ul"]) == (3, 300)
    assert steps[1]["volume_ul"] == 100 and "TMB" in steps[1]["reagent"]
    assert "room temperature" not in steps[1]["reagent"]  # the inline comment is no name
    assert steps[2]["duration_s"] == 900  # "times in seconds"
    assert parse_protocol(ELISA).instrument[2].dark  # its comment: "protect from light"
    assert (steps[4]["wavelength_nm"], steps[4]["reference_nm"]) == (450, 570)


LUCIFERASE = """\
; dual_glo.ini  (luminometer method)
; Volume in mL, Time in h unless a unit follows the number

[Dispense1]
Reagent=ONE-Glo luciferase reagent
Volume=0.05
Wells=A1:H6

[Shake1]
Seconds=120
RPM=450

[Incubate1]
Time=10 min
Temp=22

[Read1]
Mode=Luminescence

;[Read2]
;Mode=Fluorescence
;Excitation=485
"""


def test_sections_named_by_their_kind_and_a_commented_out_section() -> None:
    steps = _bench(LUCIFERASE)["instrument"]
    assert [s["op"] for s in steps] == ["dispense", "shake", "incubate", "read"]
    assert steps[0]["volume_ul"] == 50  # 0.05 in the declared mL
    assert len(steps[0]["wells"]) == 48
    assert (steps[1]["duration_s"], steps[1]["speed_rpm"]) == (120, 450)  # key's own unit
    assert steps[2]["duration_s"] == 600  # a written unit beats the declared hours
    assert steps[3]["mode"] == "luminescence"  # the ";[Read2]" fluorescence read is off


BCA = """\
; bca_method.ini -- Time in hours where no unit is given

[Reagents]
WorkingReagent=mix 50 parts reagent A with 1 part reagent B, add 20 mL to a trough
Standards=BSA 0-2000 ug/mL, 25 uL each, in duplicate

[Step1]
Action=Pipette
Reagent=BSA standard or sample
Volume=25

[Step2]
Action=Pipette
Reagent=BCA working reagent
Volume=200

[Step3]
Action=Incubate
Time=0.5
Temp=37

[Step4]
Action=Measure
Abs=562
"""


def test_a_bench_section_is_preparation_and_hours_are_declared() -> None:
    steps = _bench(BCA)["instrument"]
    assert [s["op"] for s in steps] == ["dispense", "dispense", "incubate", "read"]
    assert [s["volume_ul"] for s in steps[:2]] == [25, 200]
    assert (steps[2]["duration_s"], steps[2]["temperature_c"]) == (1800, 37)
    assert steps[3]["wavelength_nm"] == 562
    manual = [item.text for item in parse_protocol(BCA).manual]
    assert any("50 parts" in item for item in manual)  # [Reagents]: bench work


def test_every_line_break_is_kept() -> None:
    for text in (ELISA, LUCIFERASE, BCA):
        written = ini_methods_as_sentences(text)
        assert written != text
        assert written.count("\n") == text.count("\n")
    written = ini_methods_as_sentences(BCA).splitlines()
    assert written[6] == "## Plate steps"  # "[Step1]" heads the run of steps
    assert written[7].startswith("Add 25 µL of BSA standard or sample")  # on its first line


def test_a_bare_time_in_no_declared_unit_is_not_guessed() -> None:
    text = LUCIFERASE.replace("; Volume in mL, Time in h unless a unit follows the number\n",
                              "").replace("Time=10 min", "Time=10")
    incubate = parse_protocol(text).instrument[2]
    assert incubate.op == "incubate" and incubate.duration_s is None
    assert incubate.warnings  # the step says that its time is missing


NITRITE = """\
[Units]
Volume=mL
Time=s

[Griess]
Sulfanilamide=1% in 5% phosphoric acid, keep dark

[Dispense_1]
Reagent=sulfanilamide solution
Volume=0.05

[Incubate_1]
Time=600

[Dispense_2]
Reagent=NED solution
Volume=0.05

[Read_1]
Wavelength=540
"""


def test_a_units_section_declares_the_units_of_bare_numbers() -> None:
    steps = _bench(NITRITE)["instrument"]
    assert [s["op"] for s in steps] == ["dispense", "incubate", "dispense", "read"]
    assert [steps[0]["volume_ul"], steps[2]["volume_ul"]] == [50, 50]
    assert steps[1]["duration_s"] == 600
    assert steps[3]["wavelength_nm"] == 540


def test_a_section_of_prose_keeps_its_markdown_heading() -> None:
    text = ELISA + "\n[Notes]\n# Troubleshooting\nA blue blank means the TMB went off.\n"
    written = ini_methods_as_sentences(text).splitlines()
    assert written[-2] == "# Troubleshooting"
    assert not written[1].strip()  # the method's own "#" comment lines are blank


def test_texts_that_are_no_method_file_are_unchanged() -> None:
    one_step = "[Step1]\nAction=Dispense\nVolume=50\n\n[General]\nName=x\n"
    prose = ("[Note] the blank is subtracted: OD = OD450 - OD570\n[Read]\n"
             "Read the plate at 450 nm.\n[Wash]\nWash 3 times.\n")
    listed = "Steps:\n1. Add 50 uL buffer (Volume=50) [Step1]\n2. Wash [Step2]\n"
    for text in (one_step, prose, listed):
        assert ini_methods_as_sentences(text) == text


KEYED_UNITS = """\
[Method]
Title=Alkaline phosphatase, endpoint

[Step 1]
Step=1
Action=Add Substrate
Reagent=pNPP substrate
Volume (uL)=100

[Step 2]
Step=2
Action=Incubate
Time [min]=30
Temperature (°C)=37

[Step 3]
Step=3
Action=Read Absorbance
Wavelength (nm)=405
"""


def test_units_in_the_keys_and_an_op_with_its_object() -> None:
    steps = _bench(KEYED_UNITS)["instrument"]
    assert [s["op"] for s in steps] == ["dispense", "incubate", "read"]
    assert steps[0]["volume_ul"] == 100 and "pNPP" in steps[0]["reagent"]
    assert (steps[1]["duration_s"], steps[1]["temperature_c"]) == (1800, 37)
    assert (steps[2]["mode"], steps[2]["wavelength_nm"]) == ("absorbance", 405)


def test_a_method_file_saved_with_windows_line_ends() -> None:
    text = LUCIFERASE.replace("\n", "\r\n")
    assert [s["op"] for s in _bench(text)["instrument"]] == ["dispense", "shake", "incubate",
                                                            "read"]
    written = ini_methods_as_sentences(text)
    assert written.count("\r\n") == text.count("\r\n") and "\n" not in written.replace(
        "\r\n", "")


def test_the_method_s_name_is_the_title() -> None:
    assert parse_protocol(KEYED_UNITS).kit_title == "Alkaline phosphatase, endpoint"
    named = ELISA.replace("[Plate]\n", "[Info]\nAssay=IL-8 ELISA, TMB development\n")
    assert parse_protocol(named).kit_title == "IL-8 ELISA, TMB development"
