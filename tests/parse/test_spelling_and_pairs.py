"""Misspelled words from a word table, and two verbs of one action sharing an object."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.clean import correct_spelling

TITLE = "Assay\n\n"
FIRST = "Add 100 µL of sample to each well.\n"


def _steps(text: str):
    return parse_protocol(TITLE + text).instrument


@pytest.mark.parametrize("text, reagent, volume", [
    ("Adde 10 µl of the standard to its well.", "standard", 10),
    ("Pippete 25 µL of sampels into each well.", "samples", 25),
    ("Dispence 50 µL of substarte to all wells.", "substrate", 50),
])
def test_a_known_misspelling_reads_as_its_word(text, reagent, volume):
    (step,) = _steps(text)
    assert isinstance(step, DispenseStep) and reagent in step.reagent and step.volume_ul == volume


def test_spelling_keeps_case_and_whole_words_only():
    assert correct_spelling("Adde the standarts") == "Add the standards"
    assert correct_spelling("addend and standartization") == "addend and standartization"


@pytest.mark.parametrize("text, repeats", [
    ("Rinse and wash the plate 4 times with 300 µL PBS.", 4),
    ("Wash and rinse the wells three times with buffer.", 3),
    ("Wash or rinse each well 2 times.", 2),
])
def test_two_verbs_of_one_action_are_one_step(text, repeats):
    washes = [s for s in _steps(FIRST + text) if isinstance(s, WashStep)]
    assert [w.repeats for w in washes] == [repeats]


def test_two_verbs_of_two_actions_stay_two_steps():
    steps = _steps(FIRST + "Aspirate and add 100 µL of buffer to each well.")
    assert [s.op for s in steps][-2:] == ["remove", "dispense"]
