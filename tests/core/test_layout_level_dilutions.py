"""A sample's dilution written in the layout's level column is its dilution: each dilution
of one sample its own liquid, not one liquid with a label (a two-dilution titer screen had
both dilutions of every supernatant filled from one source well)."""

from __future__ import annotations

import pytest

from plateflow.errors import LayoutError
from plateflow.model.layout_io import parse_layout_csv

HEADER = "well,role,level,concentration,sample,replicate\n"


@pytest.mark.parametrize(("first", "second", "factors"), [
    ("1:1000", "1:4000", (1000, 4000)), ("1/100", "1/400", (100, 400)),
    ("10x", "40x", (10, 40)),
])
def test_a_dilution_in_the_level_column_is_the_sample_s_dilution(first, second, factors):
    layout = parse_layout_csv(HEADER + f"A3,sample,{first},,SN01,1\nA4,sample,{second},,SN01,1\n")
    wells = {w.well: w for w in layout.wells}
    assert (wells["A3"].dilution, wells["A4"].dilution) == factors
    assert wells["A3"].sample == wells["A4"].sample == "SN01"
    assert wells["A3"].label is None


def test_a_control_s_name_and_a_calibrant_s_level_stay_as_they_were():
    layout = parse_layout_csv(HEADER + "A1,calibrant,2,50 ng/mL,,1\nB1,control,NC,,,1\n")
    wells = {w.well: w for w in layout.wells}
    assert wells["A1"].level == 2 and wells["A1"].dilution is None
    assert wells["B1"].dilution is None and "NC" in (wells["B1"].sample or wells["B1"].label)


def test_a_dilution_below_one_in_the_level_column_is_refused_with_its_line():
    with pytest.raises(LayoutError, match="line 2"):
        parse_layout_csv(HEADER + "A3,sample,0.5x,,SN01,1\n")
