"""A glossary of the text's own shorthand: its terms are written out in the steps and its
lines are no steps (issue 13, abbreviations defined away from their use)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.glossaries import apply_glossary, apply_named_definitions

_STEPS = ("1. CA 100 uL/well, o/n at 4 C.\n2. PW x4, 300 uL.\n3. DA 100 uL/well, 1 h RT.\n"
          "4. PW x4, 300 uL.\n5. SUB 100 uL, 15 min RT.\n6. STP 50 uL.\n7. Read 450 nm.\n")

_GLOSSARIES = [
    ("Glossary\nCA      capture antibody, 2 ug/mL in PBS\nPW xN   plate wash, N cycles with "
     "PBS-T\nDA      detection antibody (biotin)\nSUB     substrate, TMB\nSTP     stop solution"
     ", 1 M H2SO4\no/n     overnight, here 14-16 h\nRT      room temperature\n"),
    ("Abbreviations used:\nCA = capture antibody\nPW xN = wash N times with PBS-T\n"
     "DA = detection antibody\nSUB = TMB substrate\nSTP = stop solution\n"
     "o/n = overnight (14-16 h)\nRT = room temperature\n"),
    ("Key to abbreviations\nCA: capture antibody in coating buffer\nPW xN: N washes with "
     "wash buffer\nDA: detection antibody\nSUB: substrate (TMB)\nSTP: stop solution\n"
     "o/n: overnight, 14-16 h\nRT: room temperature\n"),
]


@pytest.mark.parametrize("glossary", _GLOSSARIES)
def test_the_steps_are_read_with_the_glossary_s_words(glossary):
    steps = parse_protocol("Sandwich ELISA, shorthand\n\n" + _STEPS + "\n" + glossary).instrument
    assert [type(s) for s in steps] == [
        DispenseStep, IncubateStep, WashStep, DispenseStep, IncubateStep, WashStep,
        DispenseStep, IncubateStep, DispenseStep, ReadStep]
    assert steps[1].duration_s.min == 14 * 3600  # the glossary's hours, not a default night
    assert [steps[2].repeats, steps[2].volume_ul] == [4, 300]
    assert "capture antibody" in steps[0].reagent.lower()
    assert "stop" in steps[8].reagent.lower()


def test_a_glossary_s_lines_are_no_steps_and_keep_the_line_count():
    text = _STEPS + "\n" + _GLOSSARIES[0]
    written = apply_glossary(text)
    assert written.count("\n") == text.count("\n")
    assert "Glossary" not in written and "2 ug/mL in PBS" not in written
    assert "1. capture antibody 100 uL/well, 14-16 h at 4 C." in written


def test_a_short_list_or_a_heading_alone_changes_nothing():
    text = "Glossary\nRT   room temperature\n\n1. Add 50 uL X, 1 h RT.\n"
    assert apply_glossary(text) == text


@pytest.mark.parametrize("note", [
    "plate wash, 4 cycles with PBS-T, 300 uL.", "Plate wash: 4 cycles, 300 uL PBS-T.",
    "4 cycles of plate washing with PBS-T, 300 uL.", "Washes: 4 rounds of 300 uL PBS-T.",
])
def test_a_wash_said_by_its_noun_and_its_count_is_a_wash(note):
    steps = parse_protocol(f"ELISA\n\n1. Add 100 uL X to each well.\n2. {note}\n").instrument
    assert isinstance(steps[1], WashStep)
    assert (steps[1].repeats, steps[1].volume_ul) == (4, 300)


@pytest.mark.parametrize("materials", [
    "- Washer programs:\n  - `WP3` = 3 cycles, 300 uL/well PBS-T\n"
    "  - `WP5` = 5 cycles, 300 uL/well PBS-T\n",
    "Washer: ELx405\n  WP3: 3 x 300 uL PBS-T\n  WP5: 5 x 300 uL PBS-T\n",
    "Programs on the washer\nWP3 - 3 cycles of 300 uL PBS-T\nWP5 - 5 cycles of 300 uL PBS-T\n",
])
def test_a_program_named_once_and_run_by_its_name_is_its_definition(materials):
    text = ("IgG ELISA\n\n## Materials\n" + materials + "\n## Procedure\n"
            "1. Coat: 25 uL capture antibody per well, o/n at 4 C.\n2. Wash: run `WP3`.\n"
            "3. Block: 50 uL block buffer, 1 h.\n4. Wash: WP5.\n5. Read at 450 nm.\n")
    washes = [s for s in parse_protocol(text).instrument if isinstance(s, WashStep)]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300), (5, 300)]


def test_a_step_line_or_a_code_list_is_no_program_definition():
    text = ("- `step_1` : 25 uL beads -> all wells\n- `step_2` : read\nafter step_1 wait\n"
            "std_pg = [300, 100, 30]\nfit(std_pg)\n")
    assert apply_named_definitions(text) == text
