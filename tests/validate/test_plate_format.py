"""A text that works in a 384-well plate is not run in a 96-well plate: the run's plate must
be one the text names (a text may name a dilution plate of another format too)."""

from __future__ import annotations

import pytest

from plateflow.model.layout import PlateFormat, PlateLayout
from plateflow.validate.plate_format import check_plate_format

NINETY_SIX = PlateLayout()
THREE_84 = PlateLayout(plate=PlateFormat(size=384))


@pytest.mark.parametrize("text", [
    "Plate: white, low-volume 384-well.\nAdd 5 µL of cells per well.",
    "Dispense 10 µl into each well of a 384 well plate and read the luminescence.",
    "All additions are made in black 384-well microplates (Greiner).",
])
def test_a_text_of_another_plate_is_refused(text: str) -> None:
    found = check_plate_format(text, NINETY_SIX)
    assert len(found) == 1 and found[0].severity == "error"
    assert "--plate 384" in found[0].fix and "384-well" in found[0].message


@pytest.mark.parametrize("text, layout", [
    ("Dispense 10 µl into each well of a 384 well plate.", THREE_84),
    ("Dilute the samples in a 96-well polypropylene plate, then move 5 µL into the 384-well "
     "assay plate.", THREE_84),
    ("Add 100 µL of standard or sample to each well.", NINETY_SIX),
    ("Add 100 µL of standard or sample to each well of the 96-well strip plate.", NINETY_SIX),
])
def test_a_run_on_a_plate_the_text_names_or_names_none_passes(text: str,
                                                              layout: PlateLayout) -> None:
    assert check_plate_format(text, layout) == []


def test_the_finding_names_the_line() -> None:
    found = check_plate_format("Kinase assay\n\nUse a 1536-well plate.", NINETY_SIX)
    assert found[0].location.line == 3
