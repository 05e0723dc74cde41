"""A reservoir liquid sent to the wells of some layout roles reaches those wells only.

"Add 50 µL of conjugate to the standard and sample wells" leaves the blanks without
conjugate; read as "every well" (as the parser once did for any liquid that is not a
buffer) the blanks would turn colour and the run would still verify.  A destination
that is the whole plate ("each well, including the blank wells") or that names more than
roles ("all samples and the wells of the dilution series") stays every well.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.compile.compiler import compile_protocol
from plateflow.model.commands import Dispense
from plateflow.model.layout_io import read_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import DispenseStep
from plateflow.model.selection import WellSelection
from plateflow.parse import parse_protocol
from plateflow.parse.additions import role_addition

_PREFIX = "1. Add 100 µL of standard or sample to the wells.\n2. Incubate 1 h at 37 °C.\n"


def _third(sentence: str) -> DispenseStep:
    step = parse_protocol(f"{_PREFIX}3. {sentence}\n4. Read at 450 nm.\n").instrument[2]
    assert isinstance(step, DispenseStep)
    return step


def _roles(step: DispenseStep) -> list[str]:
    target = step.target
    return target.include if isinstance(target, WellSelection) else [target]


@pytest.mark.parametrize("sentence, roles", [
    ("Add 50 µL of HRP conjugate to the standard and sample wells.", ["standards", "samples"]),
    ("Pipette 100 uL stop solution into the control wells.", ["controls"]),
    ("Dispense 25 µl of TMB substrate to the sample wells only.", ["samples"]),
    ("Add 50 µL detection antibody to each of the calibrator, QC and sample wells.",
     ["standards", "controls", "samples"]),
])
def test_a_reservoir_liquid_to_role_wells_reaches_those_roles(sentence, roles):
    step = _third(sentence)
    assert not step.from_layout  # drawn from a reservoir, not the wells' own liquid
    assert _roles(step) == roles


@pytest.mark.parametrize("sentence", [
    "Add 100 µL of TMB to each well, including the blank wells.",
    "Add 50 µL of conjugate to all wells except none.",
    "Add 50 µl of the colour reagent to all experimental samples and to the wells of the "
    "dilution series.",
    "Add 50 µL of conjugate to every well.",
])
def test_a_destination_that_is_more_than_roles_stays_every_well(sentence):
    assert _third(sentence).target == "all"


@pytest.mark.parametrize("reagent, destination", [
    ("standard", "to the standard wells"),   # the wells' own liquid: other rules decide
    ("conjugate", "to all of the wells"),
    ("conjugate", "to the wells of the dilution series"),
])
def test_role_addition_declines_what_it_does_not_own(reagent, destination):
    assert role_addition(reagent, destination) is None


def test_compiled_conjugate_skips_the_blanks(tmp_path: Path):
    layout_csv = tmp_path / "layout.csv"
    layout_csv.write_text("well,role,level,concentration,sample,replicate\n"
                          "A1,standard,1,100,,1\nB1,standard,2,50,,1\n"
                          "C1,sample,,,S1,1\nD1,blank,,,,1\n", encoding="utf-8")
    layout = read_layout(layout_csv)
    text = ("1. Add 100 µL of standard or sample to the wells and 100 µL of assay buffer to "
            "the blank wells.\n2. Incubate 1 h at 37 °C.\n"
            "3. Add 50 µL of conjugate to the standard and sample wells.\n"
            "4. Read at 450 nm.\n")
    protocol = parse_protocol(text)
    step = next(i for i, s in enumerate(protocol.instrument)
                if getattr(s, "reagent", "") == "conjugate")
    sequence = compile_protocol(protocol, layout, load_platform("bioforge"))
    reached = {w for c in sequence.commands
               if isinstance(c, Dispense) and c.step == step and c.dest.kind == "plate"
               for w in c.dest.wells}
    assert reached == {"A1", "B1", "C1"}  # the blank D1 gets no conjugate
