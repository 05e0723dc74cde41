"""A slide deck pasted as text (issue 13): each "Slide N - Title" line heads the lines under
it, so a title's words are no step ("Slide 5 - Block", "Slide 7 - Develop") and the section
it names counts ("Slide 3 - Prep (bench)"); and a filter plate emptied on its vacuum
manifold ("-> vacuum") is a removal."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, RemoveStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("titles", [
    ("Slide 3 - Prep (bench)", "Slide 4 - Block + detect", "Slide 5 - Develop"),
    ("Slide 11: Preparation", "Slide 12: Blocking", "Slide 13: Develop and read"),
    ("SLIDE 2 — Bench prep", "SLIDE 3 — Block", "SLIDE 4 — Develop"),
])
def test_slide_titles_are_headings(titles):
    prep, block, develop = titles
    text = (f"Talk notes, ELISA in strips\n\n{prep}\n• Dilute the conjugate 1:2000 in PBST\n"
            "• Bring the substrate to RT\n\n"
            f"{block}\n• 150 µL casein / well → 45 min RT\n• conjugate 100 µL → 30 min RT\n\n"
            f"{develop}\n• TMB 100 µL → 15 min RT\n• read 450 nm\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, DispenseStep,
                                        IncubateStep, DispenseStep, IncubateStep, ReadStep]
    assert [s.volume_ul for s in steps if isinstance(s, DispenseStep)] == [150, 100, 100]


def test_one_slide_reference_is_no_deck():
    text = ("1. Add 100 µL sample to each well (as in Slide 3 - Layout).\n"
            "2. Incubate 1 h at RT.\n3. Read at 450 nm.\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]


@pytest.mark.parametrize("line", [
    "• 100 µL antigen / well → 1 h RT → vacuum",
    "• 100 µL antigen per well, 1 h RT, then vacuum",
    "• add 100 µL antigen to each well, 1 h RT; vacuum the filter plate",
])
def test_vacuum_empties_the_wells(line):
    text = ("Filter plate dot assay\n\n"
            f"{line}\n• TMB 100 µL → 10 min RT\n• read 450 nm\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, RemoveStep, DispenseStep,
                                        IncubateStep, ReadStep]
