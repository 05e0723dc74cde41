"""A fronted frame of purpose before a passive addition ("For colour development, 100 µL of
X was added per well") names the stage the step serves (issue 13): the addition is the main
clause after it, and its liquid keeps its name."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("sentence, liquid", [
    ("For colour development, 80 uL of vanillin reagent was added per well.", "vanillin"),
    ("For detection, 50 µl of the streptavidin-AP conjugate was added to each well.",
     "streptavidin-AP"),
    ("For staining, 100 ul of crystal violet solution were pipetted into every well.",
     "crystal violet"),
])
def test_the_liquid_after_a_purpose_frame_is_named(sentence, liquid):
    text = ("Samples were pipetted into the wells of the assay plate.\n"
            f"{sentence}\nAbsorbance was read at 540 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps][-2:] == [DispenseStep, ReadStep]
    assert liquid in steps[-2].reagent

