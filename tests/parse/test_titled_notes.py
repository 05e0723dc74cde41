"""A step titled by a verb over a verbless note ("Detect: 20 uL anti-IgG-HRP, 1 h RT") adds
the note's liquid; an item of a list that is "Label: value" is an item, not a heading
(issue 13, condensed step lists)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("titled", [
    "3. **Detect**: 20 uL anti-human IgG-HRP, 1 h RT.",
    "3. Develop: 20 uL TMB substrate, 1 h RT.",
    "3. Detection: 20 uL streptavidin-HRP, 1 h RT.",
    "3. Detect: 20 uL of anti-rabbit IgG-AP per well, then 1 h RT.",
])
def test_a_verb_title_over_a_note_adds_the_note_s_liquid(titled):
    text = ("ELISA\n\n1. Coat: 25 uL antigen per well, o/n 4 C.\n2. Wash: 3 cycles, 80 uL PBS-T.\n"
            f"{titled}\n4. Wash: 5 cycles, 80 uL PBS-T.\n5. Read: A450.\n")
    steps = parse_protocol(text).instrument
    kinds = [type(s) for s in steps]
    assert kinds == [DispenseStep, IncubateStep, WashStep, DispenseStep, IncubateStep, WashStep,
                     ReadStep]
    assert steps[3].volume_ul == 20 and steps[3].reagent != "unnamed reagent"
    assert [steps[2].repeats, steps[5].repeats] == [3, 5]  # two washes, not one of 8


@pytest.mark.parametrize("item", [
    "- Detection: goat anti-human IgG-HRP", "- Capture: anti-IL-6, 2 ug/mL in PBS",
    "* Conjugate: streptavidin-HRP 1:5000",
])
def test_a_labelled_item_of_a_materials_list_is_no_heading(item):
    text = ("ELISA\n\n## Materials\n" + item + "\n- Washer: BioTek 405 with the 96 manifold.\n\n"
            "## Procedure\n1. Add 20 uL sample to each well.\n2. Read at 450 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, ReadStep]


@pytest.mark.parametrize(("sentence", "liquid", "seconds"), [
    ("Bound HRP was detected with 20 uL TMB substrate for 20 min at RT in the dark.",
     "TMB substrate", 1200),
    ("Detect with 20 uL TMB for 20 min at RT.", "TMB", 1200),
    ("Colour was developed using 100 ul OPD for 10 min.", "OPD", 600),
])
def test_a_detection_or_development_with_a_volume_adds_the_liquid_and_waits(sentence, liquid,
                                                                            seconds):
    text = ("ELISA\n\nPlates were coated with 100 uL antigen per well overnight at 4 C.\n"
            f"{sentence}\nThe reaction was stopped with 50 uL stop solution and read at 450 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, DispenseStep, IncubateStep,
                                        DispenseStep, ReadStep]
    assert (steps[2].reagent, steps[3].duration_s) == (liquid, seconds)
