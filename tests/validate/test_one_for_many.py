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


def _named_layout(names: list[str]) -> PlateLayout:
    wells = [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                            sample=f"{names[(c - 2) % len(names)]}_{10 / c:g}uM")
             for r in "BC" for c in range(2, 8)]
    return PlateLayout(wells=wells, name="named doses")


@pytest.mark.parametrize(("names", "line"), [
    (["7b"], "2. Add 100 µL of fresh medium containing 7b to wells B2-C7.\n"),
    (["cisplatin"], "2. Add 100 µL of medium with cisplatin to wells B2-C7.\n"),
    (["RX-3"], "2. Pipette 100 µL of RX-3 in medium into wells B2-C7.\n"),
])
def test_one_reservoir_named_for_a_compound_the_layout_doses_is_not_verified(names, line):
    """The liquid is named for the compound the layout gives at six doses ("7b_0.1uM" ...):
    one reservoir of it is one dose for every well."""
    record = translate(START + line + END, _named_layout(names))
    checks = {f.check for f in (record.final.findings if record.final else [])}
    assert "layout.one_for_many" in checks and record.verification is not Outcome.VERIFIED


def test_a_reagent_named_for_no_dosed_compound_raises_no_such_finding():
    record = translate(START + "2. Add 100 µL of MTT in medium to wells B2-C7.\n" + END,
                       _named_layout(["7b"]))
    checks = {f.check for f in (record.final.findings if record.final else [])}
    assert "layout.one_for_many" not in checks
