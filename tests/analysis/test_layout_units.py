"""A layout that writes its units and dilutions: one curve in one unit, each dilution read."""

from __future__ import annotations

import pytest

from plateflow.analysis import analyze
from plateflow.errors import LayoutError
from plateflow.model.analysis import PlateReads
from plateflow.model.layout_io import parse_layout_csv

HEADER = "well,role,level,concentration,sample,replicate\n"
STANDARDS = ["A1,standard,1,1000 pg/mL,,1", "A2,standard,1,1000 pg/mL,,2",
             "B1,standard,2,0.5 ng/mL,,1", "B2,standard,2,500 pg/mL,,2",
             "C1,std,3,250 pg/mL,,1", "C2,std,3,0.25 ng/ml,,2",
             "D1,standard,4,0,,1", "D2,standard,4,0 pg/mL,,2", "E1,blank,,,,1", "E2,blank,,,,2"]


def signal(pg_per_ml: float) -> float:
    return 0.05 + 0.001 * pg_per_ml  # blank 0.05, linear in pg/mL


def plate(rows: list[str], in_well: dict[str, float]):
    layout = parse_layout_csv(HEADER + "\n".join(rows) + "\n")
    in_pg = {"pg/mL": 1, "ng/mL": 1000, "ng/ml": 1000, None: 1}
    values = {}
    for item in layout.wells:
        if item.role.value == "calibrant":
            factor = in_pg.get(item.unit, 1)  # a refused one (nM) gets any value
            values[item.well] = signal((item.concentration or 0.0) * factor)
        elif item.role.value == "blank":
            values[item.well] = 0.05
        else:
            values[item.well] = signal(in_well[item.well])
    return PlateReads(plate=layout.plate, values=values, source="synthetic"), layout


def test_calibrants_in_two_units_of_one_kind_make_one_curve_in_the_plates_unit():
    reads, layout = plate([*STANDARDS, "F1,sample,,,S1,1"], {"F1": 400})
    result = analyze(reads, layout, model="linear")
    assert [c.concentration for c in result.calibrants] == [0, 250, 500, 1000]
    assert result.concentration_unit == "pg/mL"  # most calibrants say so
    assert result.samples[0].concentration == pytest.approx(400, rel=1e-6)
    # Asked for another unit of the kind, the curve is read in it.
    asked = analyze(reads, layout, model="linear", concentration_unit="ng/mL")
    assert [c.concentration for c in asked.calibrants] == [0, 0.25, 0.5, 1]
    assert asked.samples[0].concentration == pytest.approx(0.4, rel=1e-6)


def test_each_dilution_of_a_sample_is_read_on_its_own_and_multiplied_back():
    rows = [*STANDARDS, "F1,sample,,1:2,mouse1,1", "F2,sample,,1:2,mouse1,2",
            "G1,sample,,1/4,mouse1,1", "H1,sample,,,mouse2,1"]
    reads, layout = plate(rows, {"F1": 800, "F2": 800, "G1": 400, "H1": 300})
    samples = {s.sample: s for s in analyze(reads, layout, model="linear").samples}
    assert set(samples) == {"mouse1 1:2", "mouse1 1:4", "mouse2"}
    assert samples["mouse1 1:2"].wells == ["F1", "F2"]
    assert (samples["mouse1 1:2"].dilution, samples["mouse1 1:4"].dilution) == (2, 4)
    assert samples["mouse1 1:2"].concentration == pytest.approx(1600, rel=1e-6)
    assert samples["mouse1 1:4"].concentration == pytest.approx(1600, rel=1e-6)
    assert samples["mouse2"].dilution == 1


@pytest.mark.parametrize("row, message", [
    ("D3,standard,5,2 nM,,1", "calibrant well D3: 2 nM cannot be expressed in pg/mL"),
    ("D3,standard,5,125,,1", "calibrant well D3 gives 125 with no unit while other calibrants "
                             "are in pg/mL"),
])
def test_calibrants_that_cannot_share_a_unit_are_refused_naming_the_well(row, message):
    reads, layout = plate([*STANDARDS, row], {})
    with pytest.raises(LayoutError, match=message):
        analyze(reads, layout, model="linear")
