"""A liquid-handler method's notes (issue 13): the section it leaves to a person before the
run ("Off-deck, before the run (human):") is bench work, a capped wait ("max hold 60 min") is
a limit and not a second wait, and a well's volume written as a sum ("40+10 µL in a well")
says what the well holds, not that something is added."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, ShakeStep
from plateflow.parse import parse_protocol

_RUN = ("Run:\n"
        " 1. Dispense 40 uL detection reagent to every well of the assay plate.\n"
        " 2. Shake the assay plate at 1000 rpm for 20 s.\n"
        " 3. Incubate the assay plate 15 min at room temperature.\n"
        " 4. Read absorbance at 562 nm.\n")


@pytest.mark.parametrize("heading", [
    "Off-deck, before the run (human):",
    "Off deck (operator):",
    "Before the run, by hand:",
])
def test_an_off_deck_section_is_bench_work(heading):
    text = (f"Protein assay, robot method notes\n\n{heading}\n  - BSA standards in 1.5 mL "
            "tubes, then 80 uL of each into column 1 of D1 (A-H).\n"
            "  - Lysates: dilute 1:4, 70 uL each into D1 cols 2-12.\n\n" + _RUN)
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, ShakeStep, IncubateStep, ReadStep]
    assert steps[0].volume_ul == 40


def test_a_run_section_is_not_taken_for_bench_work():
    steps = parse_protocol(_RUN).instrument
    assert [type(s) for s in steps] == [DispenseStep, ShakeStep, IncubateStep, ReadStep]


@pytest.mark.parametrize("limit", [
    "Max hold 45 min (the colour drifts after that).",
    "Maximum wait 30 min before the read.",
    "At most waiting 20 min, then it fades.",
])
def test_a_capped_wait_is_a_limit(limit):
    text = ("1. Add 40 uL detection reagent to each well.\n"
            f"2. Keep the plate 15 min at room temperature, lid on. {limit}\n"
            "3. Read absorbance at 562 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]
    assert steps[1].duration_s == 900


@pytest.mark.parametrize("remark", [
    "40+10 uL in a 384 well spills above that.",
    "90 + 10 µL reaches the rim of a half-area well.",
    "25+25 ul per well is the most the plate holds.",
])
def test_a_volume_written_as_a_sum_adds_nothing(remark):
    text = ("Prep (human):\n  - Lysates: dilute 1:5 in buffer.\n\nRun, in this order:\n"
            " S1. Dispense 40 uL detection reagent to every well of P2.\n"
            " S2. Shake P2 on the shaker, orbital 1000 rpm, 20 s. Do not exceed 1200 rpm:\n"
            f"     {remark}\n S3. Read absorbance at 562 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, ShakeStep, ReadStep]
