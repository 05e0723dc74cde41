"""An e-mail or a notebook that tells its run by weekday and in the first person: the weekday
label that opens a line is when, not what (parse/weekdays.py, lexicon/weekdays.yaml), and a
past verb after "I" or "we" is the step's verb ("I seeded HEK293 at ...", verbs._clause_verb)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.weekdays import blank_weekday_labels

RUN = ("Handover notes\n\n"
       "{a} I seeded HeLa at 5000 cells per well in 100 µL of medium into a 96-well plate and "
       "left them overnight at 37 °C.\n"
       "{b} add 20 µL of the compound dilutions per well, then 48 h at 37 °C.\n"
       "{c} read luminescence.\n")


@pytest.mark.parametrize("a, b, c", [
    ("Mon:", "Tue:", "Thu:"),
    ("Monday -", "Tuesday morning:", "Thursday (you):"),
    ("Wed.:", "Thurs:", "Fri afternoon:"),
])
def test_weekday_labels_open_steps(a, b, c):
    steps = parse_protocol(RUN.format(a=a, b=b, c=c)).instrument
    assert [s.op for s in steps] == ["dispense", "incubate", "dispense", "incubate", "read"]
    assert "HeLa" in steps[0].reagent and "compound" in steps[2].reagent
    assert not any(day in steps[2].reagent for day in ("Tue", "Thurs"))


def test_a_label_keeps_its_length_and_a_weekday_word_in_a_sentence_stays():
    text = "Wed morning (you): aspirate the medium.\nSat on the bench for 10 min."
    blanked = blank_weekday_labels(text)
    assert len(blanked) == len(text)
    assert blanked.split("\n")[0].strip() == "aspirate the medium."
    assert blanked.split("\n")[1] == "Sat on the bench for 10 min."


@pytest.mark.parametrize("sentence, reagent", [
    ("I seeded HEK293 at 2x10^4 cells per well in 100 µL of DMEM into a 96-well plate.",
     "HEK293"),
    ("We dispensed Jurkat cells at 1e5 per well in 50 µL into the plate.", "Jurkat"),
    ("I pipetted lysate at 10 µg per well in 80 µL of buffer into a 96-well plate.", "lysate"),
])
def test_a_first_person_past_verb_is_the_step(sentence, reagent):
    steps = parse_protocol(f"Notes\n\n{sentence}\nThen read at 450 nm.\n").instrument
    assert steps[0].op == "dispense" and reagent in steps[0].reagent
