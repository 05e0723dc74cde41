"""A list of the layout's liquids stays one addition to their wells, whatever joins its
items: coordinated adjectives, a title over it, the wells said first (issue 13, targets)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.reagents import clean_phrase


@pytest.mark.parametrize(("phrase", "name"), [
    ("100 µl calibrators, positive and negative controls and diluted samples",
     "calibrators, positive and negative controls and diluted samples"),
    ("standards, high and low controls and samples",
     "standards, high and low controls and samples"),
    ("blanks, standards and undiluted or diluted sera",
     "blanks, standards and undiluted or diluted sera"),
    ("Samples, columns 3-12, duplicates", "Samples"),
])
def test_a_list_of_liquids_keeps_its_coordinated_items(phrase, name):
    assert clean_phrase(phrase) == name


@pytest.mark.parametrize("sentence", [
    "To the appropriate wells pipette 100 µl calibrators, positive and negative controls and "
    "diluted samples.",
    "Samples: 100 uL standards, blanks and diluted samples per well.",
    "Into the wells pipette 100 ul of standards, controls or samples.",
    "Do odpowiednich studzienek odpipetować po 100 µl kalibratorów, kontroli dodatniej i "
    "ujemnej oraz rozcieńczonych próbek.\n2. Inkubować 30 minut w temperaturze pokojowej.\n"
    "3. Przemyć studzienki 3 razy buforem płuczącym.",
])
def test_the_list_goes_to_the_layout_s_wells(sentence):
    text = f"ELISA\n\n1. {sentence}\n9. Incubate 30 min.\n"
    step = parse_protocol(text).instrument[0]
    assert isinstance(step, DispenseStep) and step.volume_ul == 100
    assert step.from_layout and step.target == "sample_like"
