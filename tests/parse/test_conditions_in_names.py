"""A bracket that says how a step is done ("TMB (in the dark)", "conjugate (on ice)") is
no part of the liquid's name, and in a procedure table it holds for the row's incubation."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.reagents import clean_phrase


@pytest.mark.parametrize("phrase, name", [
    ("TMB Substrate (in the dark)", "TMB Substrate"),
    ("100 µL of HRP conjugate (keep on ice)", "HRP conjugate"),
    ("pNPP substrate (protect from light)", "pNPP substrate"),
    ("detection antibody (with gentle shaking)", "detection antibody"),
])
def test_a_condition_in_brackets_leaves_the_name(phrase: str, name: str) -> None:
    assert clean_phrase(phrase) == name


@pytest.mark.parametrize("phrase", [
    "Stop Solution (2 N H2SO4)", "Detection Ab (mouse IgG)", "Standard (lyophilised)"])
def test_a_bracket_that_says_what_the_liquid_is_stays(phrase: str) -> None:
    assert clean_phrase(phrase) == phrase


PIPE_TABLE = """\
ASSAY PROCEDURE
| Step | Reagent | Volume | Time | Temperature |
|------|---------|--------|------|-------------|
| 1 | Samples | 100 µL | 1 h | room temperature |
| 2 | Wash 3 times with Wash Buffer | 300 µL | - | - |
| 3 | HRP conjugate | 100 µL | 30 min | room temperature |
| 4 | Wash 3 times with Wash Buffer | 300 µL | - | - |
| 5 | TMB (protect from light) | 100 µL | 15 min | room temperature |
| 6 | Stop Solution | 50 µL | - | - |
"""

TAB_TABLE = (
    "Procedure\n"
    "Step\tReagent\tVolume\tIncubation\n"
    "1\tSamples\t50 µL\t2 h at RT\n"
    "2\tWash buffer, 4 washes\t350 µL\t-\n"
    "3\tSubstrate (in the dark)\t100 µL\t20 min at RT\n"
    "4\tStop solution\t100 µL\t-\n")


@pytest.mark.parametrize("text, substrate", [(PIPE_TABLE, "TMB"), (TAB_TABLE, "Substrate")])
def test_a_condition_in_a_table_row_holds_for_its_incubation(text: str, substrate: str) -> None:
    steps = parse_protocol(text).instrument
    index = next(i for i, s in enumerate(steps)
                 if isinstance(s, DispenseStep) and s.reagent == substrate)
    after = next(s for s in steps[index:] if isinstance(s, IncubateStep))
    assert after.dark
    assert not any(isinstance(s, IncubateStep) and s.dark for s in steps[:index])


def test_a_prose_sentence_keeps_its_condition_too() -> None:
    steps = parse_protocol(
        "Add 100 µL of TMB (in the dark) to each well and incubate for 15 min at room "
        "temperature. Add 50 µL of stop solution and read at 450 nm.").instrument
    assert steps[0].reagent == "TMB"
    assert any(isinstance(s, IncubateStep) and s.dark for s in steps)
