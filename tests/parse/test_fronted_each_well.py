"""'For each well that is used, pipette X', times a task takes, sentences ending in emphasis
(issue 13: targets and line structure)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.segment import segment

TITLE = "Quant kit\n\n"


@pytest.mark.parametrize("text, reagent, volume", [
    ("1. For each well that will be read (blanks included), pipette 150 µL of dye mix.",
     "dye mix", 150),
    ("1. For every used well, add 90 µL of assay buffer.", "assay buffer", 90),
    ("1. For each well you plan to fill, dispense 20 µL of reagent B.", "reagent B", 20),
])
def test_a_fronted_each_well_is_the_destination(text, reagent, volume):
    steps = parse_protocol(TITLE + text + "\n2. Read at 600 nm.\n").instrument
    assert isinstance(steps[0], DispenseStep)
    assert steps[0].reagent == reagent and steps[0].volume_ul == volume


@pytest.mark.parametrize("sentence", [
    "It takes less than a minute to read the plate.",
    "It takes about 3 min to warm up.",
    "It takes 2 minutes to finish the scan.",
])
def test_the_time_a_task_takes_is_no_wait(sentence):
    steps = parse_protocol(TITLE + "1. Add 50 µL of dye to each well.\n2. Read at 450 nm. "
                           f"{sentence}\n").instrument
    assert not any(isinstance(s, IncubateStep) for s in steps)
    assert isinstance(steps[-1], ReadStep)


def test_it_takes_a_time_to_develop_is_still_a_wait():
    steps = parse_protocol(TITLE + "1. Add 50 µL of substrate to each well. It takes 15 min "
                           "for the colour to develop.\n2. Read at 450 nm.\n").instrument
    assert any(isinstance(s, IncubateStep) and s.duration_s == 900 for s in steps)


@pytest.mark.parametrize("text, count", [
    ("1. Use a **white 384-well plate.** Add 10 µL of cells to each well.", 2),
    ("1. Add 10 µL of lysate per well. _Tip: use a multichannel._", 2),
    ("1. Add 5 µL of reagent. *Then* shake the plate for 1 min.", 2),
])
def test_a_sentence_ends_before_or_after_emphasis(text, count):
    sentences = [s for s in segment(TITLE + text).sentences if s.line > 1]
    assert len(sentences) == count
