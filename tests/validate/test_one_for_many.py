"""One reservoir for many layout liquids (check layout.one_for_many): a cell plate whose
layout plans different compounds per well, but whose text sends one reservoir of "compound
dilutions" to all of them, is not VERIFIED; the text that says "per plate map" is."""

from __future__ import annotations

import pytest

from plateflow.loop import translate
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.outcome import Outcome

START = ("Dose response\nCells were seeded the day before in 100 µL medium per well in wells "
         "B2-C7.\n1. Remove the medium from wells B2-C7.\n")
END = "3. Incubate 24 h at 37 °C.\n4. Read absorbance at 570 nm.\n"


def _layout() -> PlateLayout:
    wells = [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample=f"drug-{r}",
                            concentration=10 / c)
             for r in "BC" for c in range(2, 8)]
    return PlateLayout(wells=wells, name="doses")


def _checks(text: str) -> tuple[Outcome, set[str]]:
    record = translate(text, _layout())
    findings = record.final.findings if record.final else []
    return record.verification, {f.check for f in findings}


@pytest.mark.parametrize("line", [
    "2. Add 100 µL of the compound dilutions to wells B2-C7.\n",
    "2. Pipette 100 µL of treatment medium into wells B2-C7.\n",
    "2. Dispense 100 µL drug dilutions to the wells B2-C7.\n",
])
def test_one_reservoir_for_a_layout_of_different_liquids_is_not_verified(line):
    outcome, checks = _checks(START + line + END)
    assert "layout.one_for_many" in checks and outcome is not Outcome.VERIFIED


@pytest.mark.parametrize("line", [
    "2. Add 100 µL of the compound dilutions to wells B2-C7 per plate map.\n",
    "2. Add 100 µL of MTT reagent to wells B2-C7.\n",  # one assay reagent for every well
])
def test_the_layouts_liquids_or_one_assay_reagent_raise_no_such_finding(line):
    _, checks = _checks(START + line + END)
    assert "layout.one_for_many" not in checks
