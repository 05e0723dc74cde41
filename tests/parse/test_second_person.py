"""A student practical tells its steps to "you" (issue 13, blind set 17): "You will pipette
...", "Next you need to add ...", "Finally you'll read ..." are instructions, and "Part B -
the plate" is the heading of the part that holds them, not a line of the part before."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.segment import segment
from plateflow.parse.verbs import clause_verb


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("text, verb", [
    ("First you need to add 80 µL of diluent to each well.", "add"),
    ("Finally you will read the absorbance at 490 nm.", "read"),
    ("You'll then wash the strips twice with 250 µL PBS.", "wash"),
    ("Afterwards, you have to incubate the plate for 20 min.", "incubate"),
    ("You are going to pipette 10 µL of each standard into the wells.", "pipette"),
    ("Next, you should now shake the plate for 1 min.", "shake"),
    ("After this, you're going to aspirate the liquid from every well.", "aspirate"),
    ("Students will pipette 10 µL of each standard into row A.", "pipette"),
    ("Each group should then add 100 µL of reagent to its wells.", "add"),
    ("At this point your lab partner will read the plate at 595 nm.", "read"),
])
def test_an_instruction_told_to_you_has_its_verb(text: str, verb: str) -> None:
    hit = clause_verb(text)
    assert hit is not None and hit.lemma == verb and hit.form == "subject"


@pytest.mark.parametrize("text", [
    "You will find the buffers on the side bench.",
    "You will need a multichannel pipette and a timer.",
])
def test_what_you_find_or_need_is_no_step(text: str) -> None:
    assert clause_verb(text) is None


PRACTICAL = """\
Lab class 4: glucose in drinks

Before you begin
The kits are in the cold room; you will collect one per pair.

Part 1 - diluting the drinks
You will dilute each drink 1 in 20 with water in the plastic tubes.

Part 2 - the microplate
1. You will load 10 µL of each diluted drink and each glucose standard into the wells, in duplicate.
2. Next you need to add 200 µL of the enzyme reagent to every well you have used.
3. You'll then leave the plate at 37 °C for 15 minutes.
4. Finally you are going to read the absorbance at 505 nm.

Part 3 - your results
You will plot the standards and read off the drinks.
"""

STAGES = """\
Worksheet 7 - a serum ELISA

Stage I: before the class
You should thaw the serum samples on ice.

Stage II. The assay
Now you add 50 µL of each serum to the coated strips.
You then cover the strips and incubate them for 45 min at room temperature.
After that, you wash the strips three times with 300 µL of wash buffer.
Lastly you read the strips at 450 nm.
"""


def test_a_practical_in_the_second_person_gives_its_plate_steps() -> None:
    ops = _ops(PRACTICAL)
    assert [s["op"] for s in ops] == ["dispense", "dispense", "incubate", "read"]
    assert ops[1]["volume_ul"] == 200.0 and "enzyme reagent" in ops[1]["reagent"]
    assert ops[2]["duration_s"] == 900.0 and ops[2]["temperature_c"] == 37.0
    assert ops[3]["wavelength_nm"] == 505.0


def test_labelled_parts_are_headings() -> None:
    headings = [h for _, h in segment(PRACTICAL).headings]
    assert "Part 2 - the microplate" in headings and "Part 3 - your results" in headings
    assert [h for _, h in segment(STAGES).headings] == ["Stage I: before the class",
                                                        "Stage II. The assay"]


def test_a_part_label_before_an_instruction_is_a_step() -> None:
    text = "Plate work\n\nStage 2: wash the wells three times with 300 µL PBS.\nRead at 450 nm.\n"
    assert [s["op"] for s in _ops(text)][:1] == ["wash"]


def test_stages_in_the_second_person() -> None:
    ops = _ops(STAGES)
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "read"]
    assert ops[2]["repeats"] == 3 and ops[3]["wavelength_nm"] == 450.0


@pytest.mark.parametrize("text", [
    "You have to wait for the lamp to warm up, about 5 minutes.",
    "Wait until the reader is ready (2 min).",
    "Then wait for the instrument to finish its self-test, roughly 4 min.",
])
def test_a_wait_for_the_instrument_is_no_wait_of_the_plate(text: str) -> None:
    ops = _ops(f"Add 100 µL of sample to each well.\n{text}\nRead at 450 nm.\n")
    assert [s["op"] for s in ops] == ["dispense", "read"]


def test_a_wait_for_the_plate_stays() -> None:
    ops = _ops("Add 100 µL of sample to each well.\nWait for the plate to reach room "
               "temperature, about 10 min.\nRead at 450 nm.\n")
    assert [s["op"] for s in ops] == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("phrase, name", [
    ("each calibrator, of the blank and of each serum", "calibrator, blank and serum"),
    ("the positive control or of each serum", "positive control or serum"),
    ("standard, of the QC and of the diluent", "standard, QC and diluent"),
])
def test_of_each_inside_a_list_of_liquids(phrase: str, name: str) -> None:
    from plateflow.parse.reagents import clean_phrase
    assert clean_phrase(phrase) == name


@pytest.mark.parametrize("sentence, op", [
    ("After the incubation wash the plate 3 times with 350 µL of wash solution.", "wash"),
    ("Following the last wash add 100 µL of TMB to each well.", "dispense"),
    ("Upon coating block the wells with 200 µL of 1% BSA.", "dispense"),
])
def test_a_leading_step_noun_without_its_comma(sentence: str, op: str) -> None:
    ops = _ops(f"1. Add 100 µL of sample to each well.\n2. {sentence}\n3. Read at 450 nm.\n")
    assert [s["op"] for s in ops] == ["dispense", op, "read"]


WEEKLY = """\
Biochemistry lab - Week 5: the ELISA

Introduction
Today you are going to measure an antibody in serum. Each pair will get one strip of 8 wells.

Session 1 - coating
You'll start by adding 100 µL of the antigen solution to each of your wells. Your partner should
then cover the strip with film and leave it at 4 °C overnight.

Session 2 - detection
First you need to flick out the antigen and wash the wells three times with 200 µL of PBS-Tween.
Now you add 100 µL of your diluted serum and leave the strip for 1 hour at 37 °C.
After that, you wash again three times with PBS-Tween.
Next you will pipette 100 µL of the enzyme-labelled anti-human antibody into each well and
incubate for 30 min at 37 °C.
You then wash four times, add 100 µL of substrate and wait 15 minutes in the dark.
Finally, you read the strip at 405 nm on the plate reader.

Analysis
You will plot the absorbance against the dilution.
"""


def test_a_practical_told_to_you_and_your_partner() -> None:
    ops = _ops(WEEKLY)
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                      "wash", "dispense", "incubate", "wash", "dispense",
                                      "incubate", "read"]
    assert ops[0]["reagent"] == "antigen solution" and ops[1]["temperature_c"] == 4.0
    assert ops[8]["repeats"] == 4 and ops[11]["wavelength_nm"] == 405.0


@pytest.mark.parametrize("sentence", [
    "Start by adding 100 µL of antigen to each well.",
    "You'll start by adding 100 µL of antigen to each well.",
    "We begin by pipetting 100 µL of antigen into every well.",
])
def test_start_by_adding(sentence: str) -> None:
    ops = _ops(f"Week 3 practical\n\nCoating\n{sentence}\nRead at 450 nm.\n")
    assert ops[0]["op"] == "dispense" and ops[0]["reagent"] == "antigen"
