"""A sentence that says what some wells hold, with no volume, is plate setup, never dropped.

"Perimeter wells contain water only" has no volume for the robot to dispense; it describes
the plate for the person.  It is listed in the MANUAL part as plate setup (in the text's
words) and a warning says how to make it a robot step; a sentence saying wells get nothing
("Row H receives no standard") is listed without a warning.  A sentence that is a step
("The outer wells are filled with 200 µL water") stays one: the passive's subject is the
wells, its liquid follows "with".
"""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.well_states import states_well_contents

_TEXT = "Assay\n\n1. Add 100 µL of sample to each well.\n2. {}\n3. Read at 450 nm.\n"


@pytest.mark.parametrize("sentence", [
    "Perimeter wells contain water only.",
    "Edge wells: PBS only (no cells).",
    "Column 12 holds medium alone.",
    "The corner wells are reserved for the reference dye.",
])
def test_stated_well_contents_are_plate_setup_with_a_warning(sentence):
    protocol = parse_protocol(_TEXT.format(sentence))
    assert [m.text for m in protocol.manual if m.section == "plate setup"] == [sentence]
    assert any("says what wells hold but gives no volume" in w and "line 4" in w
               for w in protocol.warnings)
    assert len(protocol.instrument) == 2  # no step made of it


@pytest.mark.parametrize("sentence", [
    "Row H receives no standard.",
    "Columns 9-12 stay empty.",
    "Column 8 gets no DNA (blank).",
])
def test_wells_that_get_nothing_are_listed_without_a_warning(sentence):
    protocol = parse_protocol(_TEXT.format(sentence))
    assert [m.text for m in protocol.manual if m.section == "plate setup"] == [sentence]
    assert not any("says what wells hold" in w for w in protocol.warnings)


@pytest.mark.parametrize("sentence", [
    "Wells A1-A6 receive 50 µL of buffer.",   # a volume: a step, not a state
    "Incubate the wells for 10 min.",
    "Add 50 µL of substrate to each well.",
])
def test_sentences_with_a_volume_or_a_verb_first_are_no_stated_contents(sentence):
    assert not states_well_contents(sentence)


@pytest.mark.parametrize("sentence, liquid, wells", [
    ("The outer wells are filled with 200 µL sterile water to limit evaporation.",
     "sterile water", 36),
    ("Wells A1-A12 were filled with 50 µL PBS.", "PBS", 12),
    ("The edge wells were filled with 150 uL of medium.", "medium", 36),
])
def test_a_passive_fill_of_wells_dispenses_its_with_liquid(sentence, liquid, wells):
    step = parse_protocol(_TEXT.format(sentence)).instrument[1]
    assert isinstance(step, DispenseStep) and step.reagent == liquid
    assert isinstance(step.target, list) and len(step.target) == wells


@pytest.mark.parametrize("sentence", [
    "Enzymatic step 15 µL, final volume 20 µL.",
    "Detection stage 10 µL per well.",
    "Binding phase: 25 µL per well.",
])
def test_the_size_of_a_part_of_the_assay_is_no_dispense(sentence):
    protocol = parse_protocol(_TEXT.format(sentence))
    assert len(protocol.instrument) == 2  # the sample and the read, no liquid 'Enzymatic step'
    assert any(sentence[:12] in m.text for m in protocol.manual)


@pytest.mark.parametrize("first, second", [
    ("Pre-coated 96-well strip plate.", "The wells are coated with a capture antibody."),
    ("The plate comes coated.", "Wells are pre-coated with streptavidin."),
    ("The wells are coated with a capture antibody.", "Pre-coated plate: do not wash before use."),
])
def test_one_plate_start_said_twice_is_one_start(first, second):
    protocol = parse_protocol(f"Kit\n{first}\n{second}\n1. Add 100 µL of sample to each well."
                              "\n2. Read at 450 nm.\n")
    assert len(protocol.plate_start) == 1
    assert protocol.plate_start[0].on not in ("", "coating", "coated")  # the fuller one
