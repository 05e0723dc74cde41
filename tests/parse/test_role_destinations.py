"""A second liquid after ";" aimed at a layout role's wells is an addition of its own, and a
role's plural alone ("in the blanks") names that role's wells.  Lines written for these
tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

_BEFORE = "1. Add 20 uL serum to each well.\n"


@pytest.mark.parametrize("line, second", [
    ("2. 25 uL lysate per well, in duplicate; 25 uL lysis buffer in the blanks (G11, G12).",
     ("lysis buffer (blank)", ["G11", "G12"])),
    ("2. Add 5 uL compound per well; 5 uL DMSO to the control wells (column 12).",
     ("DMSO (control)", [f"{r}12" for r in "ABCDEFGH"])),
    ("2. Pipette 40 uL extract per well; 40 uL water into the background wells A1-A3.",
     ("water", ["A1", "A2", "A3"])),
])
def test_the_second_liquid_goes_to_its_own_wells(line: str, second) -> None:
    doses = [s for s in parse_protocol(_BEFORE + line + "\n").instrument
             if isinstance(s, DispenseStep)]
    assert len(doses) == 3
    assert (doses[2].reagent, doses[2].target) == second
    assert doses[1].target != doses[2].target  # the first liquid is not sent to those wells


@pytest.mark.parametrize("line, role", [
    ("2. Add 10 uL assay buffer to the blanks.", "blanks"),
    ("2. Add 10 uL calibrator diluent to the standards (column 1).", None),
    ("2. Add 15 uL diluent in the controls; then incubate 5 min.", "controls"),
])
def test_a_role_s_plural_names_its_wells(line: str, role: str | None) -> None:
    dose = [s for s in parse_protocol(_BEFORE + line + "\n").instrument
            if isinstance(s, DispenseStep)][-1]
    if role is None:  # the bracket names the wells themselves
        assert dose.target == [f"{r}1" for r in "ABCDEFGH"]
    else:
        assert dose.target == role
