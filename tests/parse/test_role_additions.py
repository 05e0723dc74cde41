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
from plateflow.errors import CompileError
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


# A name no table knows ("the LPS wells") is the layout's to resolve, never every well.

@pytest.mark.parametrize("sentence, name", [
    ("Add 50 µL of stop solution to the zebra wells.", "zebra"),
    ("Pipette 20 uL of medium into the LPS wells.", "LPS"),
    ("Dispense 30 µl of lysis reagent to each of the laminin-1 wells.", "laminin-1"),
    ("Add 20 µL of dye into the high dose wells.", "high dose"),
])
def test_a_name_the_tables_do_not_know_is_a_layout_selection(sentence, name):
    step = _third(sentence)
    assert isinstance(step.target, WellSelection) and step.target.include == [name]
    assert not step.from_layout


@pytest.mark.parametrize("sentence", [
    "Add 50 µL of stop solution to the coated wells.",
    "Add 50 µL of stop solution to the remaining wells.",
    "Add 50 µL of substrate per well.",
    "Add 50 µL of substrate to the test wells.",
])
def test_words_that_only_describe_wells_name_no_group(sentence):
    assert _third(sentence).target == "all"


def _layout(tmp_path: Path, rows: str):
    path = tmp_path / "layout.csv"
    path.write_text("well,role,level,concentration,sample,replicate,group\n" + rows,
                    encoding="utf-8")
    return read_layout(path)


def test_the_layout_resolves_the_name_or_the_compiler_refuses_it(tmp_path: Path):
    text = ("1. Add 100 µL of sample to each well.\n2. Incubate 1 h at 37 °C.\n"
            "3. Add 50 µL of LPS solution to the LPS wells.\n4. Read at 450 nm.\n")
    protocol = parse_protocol(text)
    grouped = _layout(tmp_path, "A1,sample,,,S1,1,LPS\nB1,sample,,,S1,1,\n")
    sequence = compile_protocol(protocol, grouped, load_platform("bioforge"))
    reached = {w for c in sequence.commands
               if isinstance(c, Dispense) and c.step == 2 and c.dest.kind == "plate"
               for w in c.dest.wells}
    assert reached == {"A1"}
    plain = _layout(tmp_path, "A1,sample,,,S1,1,\nB1,sample,,,S1,1,\n")
    with pytest.raises(CompileError, match=r"the LPS wells.*no group LPS.*CSV column 'group'"):
        compile_protocol(protocol, plain, load_platform("bioforge"))


@pytest.mark.parametrize("sentence, roles", [
    ("Add 100 µL of conjugate to the sample and standard wells, and to the blank wells.",
     ["samples", "standards", "blanks"]),
    ("Pipette 50 µL detection antibody into the standard wells and into the control wells.",
     ["standards", "controls"]),
    ("Dispense 25 µl substrate to the calibrator wells, then to the sample wells.",
     ["standards", "samples"]),
])
def test_every_list_of_role_wells_counts(sentence, roles):
    assert _roles(_third(sentence)) == roles
